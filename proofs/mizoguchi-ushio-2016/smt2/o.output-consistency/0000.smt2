; relcheck query o.output-consistency:00:y0:eps=kappa
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xa1 () Real)
(declare-fun xa0 () Real)
(declare-fun xb1 () Real)
(declare-fun xb0 () Real)
(declare-fun y1 () Int)
(declare-fun y2 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (= (/ 1.0 20.0) eps))
(assert
 (let ((?x46 (+ (* 1.0 eps) 0.0)))
 (let (($x58 (and (<= (* 1.0 (- xa1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x46) (<= (- (* 1.0 (- xa1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x46))))
 (let (($x54 (and (<= (* 1.0 (- xa0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x46) (<= (- (* 1.0 (- xa0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x46))))
 (and $x54 $x58)))))
(assert
 (let ((?x46 (+ (* 1.0 eps) 0.0)))
 (let (($x71 (and (<= (* 1.0 (- xb1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x46) (<= (- (* 1.0 (- xb1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x46))))
 (let (($x67 (and (<= (* 1.0 (- xb0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x46) (<= (- (* 1.0 (- xb0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x46))))
 (and $x67 $x71)))))
(assert
 (let ((?x130 (to_real y1)))
 (let ((?x132 (- ?x130 (/ 1.0 2.0))))
 (let ((?x128 (* (/ 4507.0 2000.0) xa1)))
 (let ((?x129 (+ (+ 0.0 (* (/ 13521.0 5000.0) xa0)) ?x128)))
 (or (and (< ?x132 ?x129) (< ?x129 (+ ?x130 (/ 1.0 2.0)))) (= ?x129 ?x132)))))))
(assert
 (let ((?x162 (to_real y2)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x160 (* (/ 4507.0 2000.0) xb1)))
 (let ((?x161 (+ (+ 0.0 (* (/ 13521.0 5000.0) xb0)) ?x160)))
 (or (and (< ?x163 ?x161) (< ?x161 (+ ?x162 (/ 1.0 2.0)))) (= ?x161 ?x163)))))))
(assert
 (< y1 y2))
(check-sat)
