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
 (let ((?x50 (+ (* 1.0 eps) 0.0)))
 (let (($x61 (<= (- (* 1.0 (- xa1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x50)))
 (let ((?x58 (* 1.0 (- xa1 (* (/ 1.0 10.0) (to_real c_k1))))))
 (let (($x53 (<= (- (* 1.0 (- xa0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x50)))
 (let ((?x48 (* 1.0 (- xa0 (* (/ 1.0 10.0) (to_real c_k0))))))
 (and (and (<= ?x48 ?x50) $x53) (and (<= ?x58 ?x50) $x61))))))))
(assert
 (let ((?x50 (+ (* 1.0 eps) 0.0)))
 (let (($x74 (<= (- (* 1.0 (- xb1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x50)))
 (let ((?x71 (* 1.0 (- xb1 (* (/ 1.0 10.0) (to_real c_k1))))))
 (let (($x68 (<= (- (* 1.0 (- xb0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x50)))
 (let ((?x65 (* 1.0 (- xb0 (* (/ 1.0 10.0) (to_real c_k0))))))
 (and (and (<= ?x65 ?x50) $x68) (and (<= ?x71 ?x50) $x74))))))))
(assert
 (let ((?x79 (/ 1.0 2.0)))
 (let ((?x77 (to_real y1)))
 (let ((?x80 (- ?x77 ?x79)))
 (let ((?x89 (+ (* (/ 13521.0 5000.0) xa0) (* (/ 4507.0 2000.0) xa1))))
 (or (and (< ?x80 ?x89) (< ?x89 (+ ?x77 ?x79))) (= ?x89 ?x80)))))))
(assert
 (let ((?x79 (/ 1.0 2.0)))
 (let ((?x96 (to_real y2)))
 (let ((?x97 (- ?x96 ?x79)))
 (let ((?x100 (+ (* (/ 13521.0 5000.0) xb0) (* (/ 4507.0 2000.0) xb1))))
 (or (and (< ?x97 ?x100) (< ?x100 (+ ?x96 ?x79))) (= ?x100 ?x97)))))))
(assert
 (< y1 y2))
(check-sat)
