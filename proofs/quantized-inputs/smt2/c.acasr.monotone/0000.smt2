; relcheck query c.acasr.monotone:all:all
; expected status: unsat
; monotonicity, piece all
(set-info :status unsat)
(declare-const c_k0 Int)
(declare-const c_k1 Int)
(declare-const xi0 Real)
(declare-const xi1 Real)
(declare-const eps Real)
(declare-const eps2 Real)
(assert (>= (to_real c_k0) 0.0))
(assert (<= (to_real c_k0) 30.0))
(assert (>= (to_real c_k1) 0.0))
(assert (<= (to_real c_k1) 30.0))
(assert (>= eps (/ 1.0 200.0)))
(assert (<= eps eps2))
(assert (and (and (<= (+ (* (/ 1.0 100.0) (to_real c_k0)) (- xi0)) eps) (<= (+ (* (- (/ 1.0 100.0)) (to_real c_k0)) xi0) eps) (<= (+ (* (/ 1.0 100.0) (to_real c_k1)) (- xi1)) eps) (<= (+ (* (- (/ 1.0 100.0)) (to_real c_k1)) xi1) eps)) (or (> (+ (* (/ 1.0 100.0) (to_real c_k0)) (- xi0)) eps2) (> (+ (* (- (/ 1.0 100.0)) (to_real c_k0)) xi0) eps2) (> (+ (* (/ 1.0 100.0) (to_real c_k1)) (- xi1)) eps2) (> (+ (* (- (/ 1.0 100.0)) (to_real c_k1)) xi1) eps2))))
(check-sat)
