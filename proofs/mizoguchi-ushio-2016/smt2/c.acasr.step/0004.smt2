; relcheck query c.acasr.step:10:u0:all
; expected status: unsat
; mode 10, abstract input ['4/125'], piece all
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
 (let ((?x284 (/ 1.0 200.0)))
 (>= eps ?x284)))
(assert
 (let ((?x56 (+ (* 1.0 eps) 0.0)))
 (let (($x105 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x56)))
 (let ((?x160 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x48 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x56)))
 (let ((?x166 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x166 ?x56) $x48) (and (<= ?x160 ?x56) $x105))))))))
(assert
 (let ((?x106 (/ 1.0 2.0)))
 (let ((?x64 (to_real s_e0_k0)))
 (let ((?x232 (- ?x64 ?x106)))
 (let ((?x162 (+ (* ?x106 (to_real c_k0)) (/ 36056.0 3125.0))))
 (or (and (< ?x232 ?x162) (< ?x162 (+ ?x64 ?x106))) (= ?x162 ?x232)))))))
(assert
 (let ((?x106 (/ 1.0 2.0)))
 (let ((?x79 (to_real s_e0_k1)))
 (let ((?x138 (- ?x79 ?x106)))
 (let ((?x181 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 3125.0))))
 (or (and (< ?x138 ?x181) (< ?x181 (+ ?x79 ?x106))) (= ?x181 ?x138)))))))
(assert
 (let (($x60 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x60 $x60)))
(assert
 (let ((?x167 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps)))))
(let ((?x89 (+ ?x167 0.0)))
(let ((?x130 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 312500.0)))))
(let ((?x142 (* 1.0 ?x130)))
(let ((?x96 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) (+ (* (/ 1.0 2.0) xi0) (/ 9014.0 78125.0)))))
(let ((?x100 (* 1.0 ?x96)))
(let (($x139 (and (and (<= ?x100 ?x89) (<= (- ?x100) ?x89)) (and (<= ?x142 ?x89) (<= (- ?x142) ?x89)))))
(let (($x60 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
(let (($x147 (or (not $x60) (not $x139))))
(or $x147 $x147)))))))))))
(check-sat)
