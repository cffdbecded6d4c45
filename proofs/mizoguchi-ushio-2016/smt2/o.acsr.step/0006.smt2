; relcheck query o.acsr.step:11:u0:all
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (let ((?x60 (/ 1.0 20.0)))
 (>= eps ?x60)))
(assert
 (let ((?x76 (+ (* 1.0 eps) 0.0)))
 (let (($x38 (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x76)))
 (let ((?x58 (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))))
 (let (($x50 (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x76)))
 (let ((?x46 (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))))
 (and (and (<= ?x46 ?x76) $x50) (and (<= ?x58 ?x76) $x38))))))))
(assert
 (let ((?x42 (/ 1.0 2.0)))
 (let ((?x26 (to_real s0_e0_k0)))
 (let ((?x71 (- ?x26 ?x42)))
 (let ((?x82 (+ (* ?x42 (to_real c_k0)) (/ 18028.0 15625.0))))
 (or (and (< ?x71 ?x82) (< ?x82 (+ ?x26 ?x42))) (= ?x82 ?x71)))))))
(assert
 (let ((?x42 (/ 1.0 2.0)))
 (let ((?x35 (to_real s0_e0_k1)))
 (let ((?x36 (- ?x35 ?x42)))
 (let ((?x34 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 31250.0))))
 (or (and (< ?x36 ?x34) (< ?x34 (+ ?x35 ?x42))) (= ?x34 ?x36)))))))
(assert
 (let ((?x158 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))))
(let ((?x136 (+ (* 1.0 ?x158) 0.0)))
(let ((?x338 (- (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 312500.0)) (* (/ 1.0 10.0) (to_real s0_e0_k1)))))
(let ((?x292 (* 1.0 ?x338)))
(let ((?x216 (- (+ (* (/ 1.0 2.0) xi0) (/ 9014.0 78125.0)) (* (/ 1.0 10.0) (to_real s0_e0_k0)))))
(let ((?x12 (* 1.0 ?x216)))
(let (($x52 (and (and (<= ?x12 ?x136) (<= (- ?x12) ?x136)) (and (<= ?x292 ?x136) (<= (- ?x292) ?x136)))))
(let (($x169 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x128 (not $x169)))
(or $x128 (or $x128 (not $x52)))))))))))))
(check-sat)
