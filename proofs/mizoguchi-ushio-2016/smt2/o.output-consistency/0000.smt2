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
 (= eps (/ 1.0 20.0)))
(assert
 (let ((?x32 (+ (* 1.0 eps) 0.0)))
 (let (($x43 (<= (- (* 1.0 (- xa1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x32)))
 (let ((?x40 (* 1.0 (- xa1 (* (/ 1.0 10.0) (to_real c_k1))))))
 (let (($x35 (<= (- (* 1.0 (- xa0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x32)))
 (let ((?x29 (* 1.0 (- xa0 (* (/ 1.0 10.0) (to_real c_k0))))))
 (and (and (<= ?x29 ?x32) $x35) (and (<= ?x40 ?x32) $x43))))))))
(assert
 (let ((?x32 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (<= (- (* 1.0 (- xb1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x32)))
 (let ((?x53 (* 1.0 (- xb1 (* (/ 1.0 10.0) (to_real c_k1))))))
 (let (($x50 (<= (- (* 1.0 (- xb0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x32)))
 (let ((?x47 (* 1.0 (- xb0 (* (/ 1.0 10.0) (to_real c_k0))))))
 (and (and (<= ?x47 ?x32) $x50) (and (<= ?x53 ?x32) $x56))))))))
(assert
 (let ((?x61 (/ 1.0 2.0)))
 (let ((?x59 (to_real y1)))
 (let ((?x62 (- ?x59 ?x61)))
 (let ((?x71 (+ (* (/ 13521.0 5000.0) xa0) (* (/ 4507.0 2000.0) xa1))))
 (or (and (< ?x62 ?x71) (< ?x71 (+ ?x59 ?x61))) (= ?x71 ?x62)))))))
(assert
 (let ((?x61 (/ 1.0 2.0)))
 (let ((?x78 (to_real y2)))
 (let ((?x79 (- ?x78 ?x61)))
 (let ((?x82 (+ (* (/ 13521.0 5000.0) xb0) (* (/ 4507.0 2000.0) xb1))))
 (or (and (< ?x79 ?x82) (< ?x82 (+ ?x78 ?x61))) (= ?x82 ?x79)))))))
(assert
 (< y1 y2))
(check-sat)
