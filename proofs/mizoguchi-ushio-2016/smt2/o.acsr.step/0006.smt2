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
 (let ((?x170 (/ 1.0 20.0)))
 (>= eps ?x170)))
(assert
 (let ((?x202 (+ (* 1.0 eps) 0.0)))
 (let (($x53 (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x202)))
 (let ((?x112 (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))))
 (let (($x227 (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x202)))
 (let ((?x76 (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))))
 (and (and (<= ?x76 ?x202) $x227) (and (<= ?x112 ?x202) $x53))))))))
(assert
 (let ((?x90 (/ 1.0 2.0)))
 (let ((?x64 (to_real s0_e0_k0)))
 (let ((?x63 (- ?x64 ?x90)))
 (let ((?x80 (+ (* ?x90 (to_real c_k0)) (/ 18028.0 15625.0))))
 (or (and (< ?x63 ?x80) (< ?x80 (+ ?x64 ?x90))) (= ?x80 ?x63)))))))
(assert
 (let ((?x90 (/ 1.0 2.0)))
 (let ((?x79 (to_real s0_e0_k1)))
 (let ((?x167 (- ?x79 ?x90)))
 (let ((?x58 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 31250.0))))
 (or (and (< ?x167 ?x58) (< ?x58 (+ ?x79 ?x90))) (= ?x58 ?x167)))))))
(assert
 (let ((?x103 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))))
(let ((?x184 (+ (* 1.0 ?x103) 0.0)))
(let ((?x111 (- (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 312500.0)) (* (/ 1.0 10.0) (to_real s0_e0_k1)))))
(let ((?x219 (* 1.0 ?x111)))
(let ((?x226 (- (+ (* (/ 1.0 2.0) xi0) (/ 9014.0 78125.0)) (* (/ 1.0 10.0) (to_real s0_e0_k0)))))
(let ((?x210 (* 1.0 ?x226)))
(let (($x237 (and (and (<= ?x210 ?x184) (<= (- ?x210) ?x184)) (and (<= ?x219 ?x184) (<= (- ?x219) ?x184)))))
(let (($x215 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x240 (not $x215)))
(or $x240 (or $x240 (not $x237)))))))))))))
(check-sat)
