; relcheck query o.acsr.monotone:all
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun eps2 () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 6))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 6))
(assert
 (<= (/ 1.0 40.0) eps))
(assert
 (<= eps eps2))
(assert
 (let ((?x50 (+ (* 1.0 eps) 0.0)))
 (let ((?x54 (* 1.0 (- (* (/ 1.0 20.0) (to_real c_k1)) xi1))))
 (let ((?x60 (- ?x54)))
 (let (($x58 (and (<= (* 1.0 (- (* (/ 1.0 20.0) (to_real c_k0)) xi0)) ?x50) (<= (- (* 1.0 (- (* (/ 1.0 20.0) (to_real c_k0)) xi0))) ?x50))))
 (and $x58 (and (<= ?x54 ?x50) (<= ?x60 ?x50))))))))
(assert
 (let ((?x65 (+ (* 1.0 eps2) 0.0)))
(let ((?x54 (* 1.0 (- (* (/ 1.0 20.0) (to_real c_k1)) xi1))))
(let ((?x60 (- ?x54)))
(let (($x68 (and (<= (* 1.0 (- (* (/ 1.0 20.0) (to_real c_k0)) xi0)) ?x65) (<= (- (* 1.0 (- (* (/ 1.0 20.0) (to_real c_k0)) xi0))) ?x65))))
(not (and $x68 (and (<= ?x54 ?x65) (<= ?x60 ?x65)))))))))
(check-sat)
