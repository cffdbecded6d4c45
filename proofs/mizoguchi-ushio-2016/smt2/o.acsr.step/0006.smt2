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
 (let ((?x193 (/ 1.0 20.0)))
 (>= eps ?x193)))
(assert
 (let ((?x232 (+ (* 1.0 eps) 0.0)))
 (let (($x197 (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x232)))
 (let ((?x240 (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))))
 (let (($x76 (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x232)))
 (let ((?x61 (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))))
 (and (and (<= ?x61 ?x232) $x76) (and (<= ?x240 ?x232) $x197))))))))
(assert
 (let ((?x223 (/ 1.0 2.0)))
 (let ((?x64 (to_real s0_e0_k0)))
 (let ((?x189 (- ?x64 ?x223)))
 (let ((?x166 (+ (* ?x223 (to_real c_k0)) (/ 18028.0 15625.0))))
 (or (and (< ?x189 ?x166) (< ?x166 (+ ?x64 ?x223))) (= ?x166 ?x189)))))))
(assert
 (let ((?x223 (/ 1.0 2.0)))
 (let ((?x79 (to_real s0_e0_k1)))
 (let ((?x228 (- ?x79 ?x223)))
 (let ((?x108 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 31250.0))))
 (or (and (< ?x228 ?x108) (< ?x108 (+ ?x79 ?x223))) (= ?x108 ?x228)))))))
(assert
 (let ((?x184 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))))
(let ((?x250 (+ (* 1.0 ?x184) 0.0)))
(let ((?x42 (- (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 312500.0)) (* (/ 1.0 10.0) (to_real s0_e0_k1)))))
(let ((?x49 (* 1.0 ?x42)))
(let ((?x135 (- (+ (* (/ 1.0 2.0) xi0) (/ 9014.0 78125.0)) (* (/ 1.0 10.0) (to_real s0_e0_k0)))))
(let ((?x229 (* 1.0 ?x135)))
(let (($x85 (and (and (<= ?x229 ?x250) (<= (- ?x229) ?x250)) (and (<= ?x49 ?x250) (<= (- ?x49) ?x250)))))
(let (($x155 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x72 (not $x155)))
(or $x72 (or $x72 (not $x85)))))))))))))
(check-sat)
