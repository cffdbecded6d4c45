; relcheck query o.output-consistency:run:y0:eps=kappa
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
 (<= c_k0 6))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 6))
(assert
 (= (/ 1.0 40.0) eps))
(assert
 (let ((?x46 (+ (* 1.0 eps) 0.0)))
 (let (($x58 (and (<= (* 1.0 (- xa1 (* (/ 1.0 20.0) (to_real c_k1)))) ?x46) (<= (- (* 1.0 (- xa1 (* (/ 1.0 20.0) (to_real c_k1))))) ?x46))))
 (let (($x54 (and (<= (* 1.0 (- xa0 (* (/ 1.0 20.0) (to_real c_k0)))) ?x46) (<= (- (* 1.0 (- xa0 (* (/ 1.0 20.0) (to_real c_k0))))) ?x46))))
 (and $x54 $x58)))))
(assert
 (let ((?x46 (+ (* 1.0 eps) 0.0)))
 (let (($x71 (and (<= (* 1.0 (- xb1 (* (/ 1.0 20.0) (to_real c_k1)))) ?x46) (<= (- (* 1.0 (- xb1 (* (/ 1.0 20.0) (to_real c_k1))))) ?x46))))
 (let (($x67 (and (<= (* 1.0 (- xb0 (* (/ 1.0 20.0) (to_real c_k0)))) ?x46) (<= (- (* 1.0 (- xb0 (* (/ 1.0 20.0) (to_real c_k0))))) ?x46))))
 (and $x67 $x71)))))
(assert
 (let (($x133 (and (< (- (to_real y1) (/ 1.0 2.0)) (+ 0.0 (* 10.0 xa0))) (< (+ 0.0 (* 10.0 xa0)) (+ (to_real y1) (/ 1.0 2.0))))))
 (or $x133 (= (+ 0.0 (* 10.0 xa0)) (- (to_real y1) (/ 1.0 2.0))))))
(assert
 (let (($x161 (and (< (- (to_real y2) (/ 1.0 2.0)) (+ 0.0 (* 10.0 xb0))) (< (+ 0.0 (* 10.0 xb0)) (+ (to_real y2) (/ 1.0 2.0))))))
 (or $x161 (= (+ 0.0 (* 10.0 xb0)) (- (to_real y2) (/ 1.0 2.0))))))
(assert
 (< y1 y2))
(check-sat)
