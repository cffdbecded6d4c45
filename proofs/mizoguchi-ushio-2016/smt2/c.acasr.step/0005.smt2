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
 (let ((?x205 (/ 1.0 200.0)))
 (>= eps ?x205)))
(assert
 (let ((?x206 (+ (* 1.0 eps) 0.0)))
 (let (($x57 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x206)))
 (let ((?x280 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x63 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x206)))
 (let ((?x96 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x96 ?x206) $x63) (and (<= ?x280 ?x206) $x57))))))))
(assert
 (let ((?x116 (/ 1.0 2.0)))
 (let ((?x64 (to_real s_e0_k0)))
 (let ((?x117 (- ?x64 ?x116)))
 (let ((?x98 (+ (* ?x116 (to_real c_k0)) (/ 72112.0 3125.0))))
 (or (and (< ?x117 ?x98) (< ?x98 (+ ?x64 ?x116))) (= ?x98 ?x117)))))))
(assert
 (let ((?x116 (/ 1.0 2.0)))
 (let ((?x79 (to_real s_e0_k1)))
 (let ((?x58 (- ?x79 ?x116)))
 (let ((?x50 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 78102.0 3125.0))))
 (or (and (< ?x58 ?x50) (< ?x50 (+ ?x79 ?x116))) (= ?x50 ?x58)))))))
(assert
 (let (($x240 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x240 $x240)))
(assert
 (let ((?x41 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps)))))
(let ((?x175 (+ ?x41 0.0)))
(let ((?x84 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 156250.0)))))
(let ((?x171 (* 1.0 ?x84)))
(let ((?x56 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) (+ (* (/ 1.0 2.0) xi0) (/ 18028.0 78125.0)))))
(let ((?x37 (* 1.0 ?x56)))
(let (($x166 (and (and (<= ?x37 ?x175) (<= (- ?x37) ?x175)) (and (<= ?x171 ?x175) (<= (- ?x171) ?x175)))))
(let (($x240 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
(let (($x54 (or (not $x240) (not $x166))))
(or $x54 $x54)))))))))))
(check-sat)
