; relcheck query c.acasr.init:run:['0', '0']:x0_0
; expected status: sat
(set-info :status sat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun x0_0 () Real)
(declare-fun x0_1 () Real)
(assert
 (= 0.0 x0_0))
(assert
 (= 0.0 x0_1))
(assert
 (let (($x42 (and (>= (/ 1.0 200.0) (* 1.0 (- 0.0 x0_1))) (>= (/ 1.0 200.0) (- (* 1.0 (- 0.0 x0_1)))))))
(let (($x38 (and (>= (/ 1.0 200.0) (* 1.0 (- 0.0 x0_0))) (>= (/ 1.0 200.0) (- (* 1.0 (- 0.0 x0_0)))))))
(and $x38 $x42))))
(check-sat)
