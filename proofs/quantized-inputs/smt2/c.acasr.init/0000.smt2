; relcheck query c.acasr.init:run:['0', '0']:x0_0
; expected status: sat
(set-info :status sat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun x0_0 () Real)
(declare-fun x0_1 () Real)
(assert
 (= x0_0 0.0))
(assert
 (= x0_1 0.0))
(assert
 (let (($x43 (and (<= (* 1.0 (- 0.0 x0_1)) (/ 1.0 200.0)) (<= (- (* 1.0 (- 0.0 x0_1))) (/ 1.0 200.0)))))
(let (($x37 (and (<= (* 1.0 (- 0.0 x0_0)) (/ 1.0 200.0)) (<= (- (* 1.0 (- 0.0 x0_0))) (/ 1.0 200.0)))))
(and $x37 $x43))))
(check-sat)
