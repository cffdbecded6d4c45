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
 (>= eps (/ 1.0 40.0)))
(assert
 (<= eps eps2))
(assert
 (let ((?x30 (+ (* 1.0 eps) 0.0)))
 (let ((?x38 (* 1.0 (- (* (/ 1.0 20.0) (to_real c_k1)) xi1))))
 (let ((?x40 (- ?x38)))
 (let ((?x27 (* 1.0 (- (* (/ 1.0 20.0) (to_real c_k0)) xi0))))
 (let ((?x32 (- ?x27)))
 (and (and (<= ?x27 ?x30) (<= ?x32 ?x30)) (and (<= ?x38 ?x30) (<= ?x40 ?x30)))))))))
(assert
 (let ((?x45 (+ (* 1.0 eps2) 0.0)))
(let ((?x38 (* 1.0 (- (* (/ 1.0 20.0) (to_real c_k1)) xi1))))
(let ((?x40 (- ?x38)))
(let ((?x27 (* 1.0 (- (* (/ 1.0 20.0) (to_real c_k0)) xi0))))
(let ((?x32 (- ?x27)))
(let (($x52 (and (and (<= ?x27 ?x45) (<= ?x32 ?x45)) (and (<= ?x38 ?x45) (<= ?x40 ?x45)))))
(not $x52))))))))
(check-sat)
