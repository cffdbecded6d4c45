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
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (>= eps (/ 1.0 20.0)))
(assert
 (<= eps eps2))
(assert
 (let ((?x48 (+ (* 1.0 eps) 0.0)))
 (let ((?x56 (* 1.0 (- (* (/ 1.0 10.0) (to_real c_k1)) xi1))))
 (let ((?x58 (- ?x56)))
 (let ((?x46 (* 1.0 (- (* (/ 1.0 10.0) (to_real c_k0)) xi0))))
 (let ((?x50 (- ?x46)))
 (and (and (<= ?x46 ?x48) (<= ?x50 ?x48)) (and (<= ?x56 ?x48) (<= ?x58 ?x48)))))))))
(assert
 (let ((?x63 (+ (* 1.0 eps2) 0.0)))
(let ((?x56 (* 1.0 (- (* (/ 1.0 10.0) (to_real c_k1)) xi1))))
(let ((?x58 (- ?x56)))
(let ((?x46 (* 1.0 (- (* (/ 1.0 10.0) (to_real c_k0)) xi0))))
(let ((?x50 (- ?x46)))
(let (($x70 (and (and (<= ?x46 ?x63) (<= ?x50 ?x63)) (and (<= ?x56 ?x63) (<= ?x58 ?x63)))))
(not $x70))))))))
(check-sat)
