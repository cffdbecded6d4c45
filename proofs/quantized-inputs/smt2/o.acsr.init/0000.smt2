; relcheck query o.acsr.init:x0_0
; expected status: unsat
(set-info :status unsat)
(declare-const x0_0 Real)
(declare-const x0_1 Real)
(assert (= x0_0 0.0))
(assert (= x0_1 0.0))
(assert (or (> x0_0 (/ 1.0 40.0)) (> (- x0_0) (/ 1.0 40.0)) (> x0_1 (/ 1.0 40.0)) (> (- x0_1) (/ 1.0 40.0))))
(check-sat)
