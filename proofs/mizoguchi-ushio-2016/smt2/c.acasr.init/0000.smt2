; relcheck query c.acasr.init:00:['0', '0']:x0_0
; expected status: sat
(set-info :status sat)
(declare-const x0_0 Real)
(declare-const x0_1 Real)
(assert (= x0_0 0.0))
(assert (= x0_1 0.0))
(assert (and (<= (- x0_0) (/ 1.0 200.0)) (<= x0_0 (/ 1.0 200.0)) (<= (- x0_1) (/ 1.0 200.0)) (<= x0_1 (/ 1.0 200.0))))
(check-sat)
