; relcheck query c.acasr.step:10:u1:all
; expected status: unsat
; mode 10, abstract input ['8/125'], piece all
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s_e0_k0 () Int)
(declare-fun s_e0_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (let ((?x200 (/ 1.0 200.0)))
 (>= eps ?x200)))
(assert
 (let ((?x150 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x150)))
 (let ((?x284 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x116 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x150)))
 (let ((?x106 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x106 ?x150) $x116) (and (<= ?x284 ?x150) $x191))))))))
(assert
 (let ((?x165 (/ 1.0 2.0)))
 (let ((?x64 (to_real s_e0_k0)))
 (let ((?x195 (- ?x64 ?x165)))
 (let ((?x239 (+ (* ?x165 (to_real c_k0)) (/ 72112.0 3125.0))))
 (or (and (< ?x195 ?x239) (< ?x239 (+ ?x64 ?x165))) (= ?x239 ?x195)))))))
(assert
 (let ((?x165 (/ 1.0 2.0)))
 (let ((?x79 (to_real s_e0_k1)))
 (let ((?x194 (- ?x79 ?x165)))
 (let ((?x230 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 78102.0 3125.0))))
 (or (and (< ?x194 ?x230) (< ?x230 (+ ?x79 ?x165))) (= ?x230 ?x194)))))))
(assert
 (let (($x126 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x126 $x126)))
(assert
 (let ((?x123 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps)))))
(let ((?x48 (+ ?x123 0.0)))
(let ((?x152 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 156250.0)))))
(let ((?x51 (* 1.0 ?x152)))
(let ((?x58 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) (+ (* (/ 1.0 2.0) xi0) (/ 18028.0 78125.0)))))
(let ((?x229 (* 1.0 ?x58)))
(let (($x40 (and (and (<= ?x229 ?x48) (<= (- ?x229) ?x48)) (and (<= ?x51 ?x48) (<= (- ?x51) ?x48)))))
(let (($x126 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
(let (($x174 (or (not $x126) (not $x40))))
(or $x174 $x174)))))))))))
(check-sat)
