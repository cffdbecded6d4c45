; relcheck query o.acsr.step:11:u1:e0:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x100 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x167 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let (($x173 (> (* 1.0 (- ?x167 ?x158)) ?x100)))
(let (($x135 (or $x173)))
(and $x135))))))))
(check-sat)
