; relcheck query o.acsr.init:x0_0
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun x0_0 () Real)
(declare-fun x0_1 () Real)
(assert
 (= 0.0 x0_0))
(assert
 (= 0.0 x0_1))
(assert
 (let (($x42 (and (>= (/ 1.0 40.0) (* 1.0 (- x0_1 0.0))) (>= (/ 1.0 40.0) (- (* 1.0 (- x0_1 0.0)))))))
(let (($x38 (and (>= (/ 1.0 40.0) (* 1.0 (- x0_0 0.0))) (>= (/ 1.0 40.0) (- (* 1.0 (- x0_0 0.0)))))))
(not (and $x38 $x42)))))
(check-sat)
