; relcheck query o.acsr.step:10:u1:all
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
 (let ((?x302 (/ 1.0 20.0)))
 (>= eps ?x302)))
(assert
 (let ((?x150 (+ (* 1.0 eps) 0.0)))
 (let (($x104 (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x150)))
 (let ((?x59 (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))))
 (let (($x215 (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x150)))
 (let ((?x44 (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))))
 (and (and (<= ?x44 ?x150) $x215) (and (<= ?x59 ?x150) $x104))))))))
(assert
 (let ((?x290 (/ 1.0 2.0)))
 (let ((?x64 (to_real s0_e0_k0)))
 (let ((?x323 (- ?x64 ?x290)))
 (let ((?x210 (+ (* ?x290 (to_real c_k0)) (/ 36056.0 15625.0))))
 (or (and (< ?x323 ?x210) (< ?x210 (+ ?x64 ?x290))) (= ?x210 ?x323)))))))
(assert
 (let ((?x290 (/ 1.0 2.0)))
 (let ((?x79 (to_real s0_e0_k1)))
 (let ((?x255 (- ?x79 ?x290)))
 (let ((?x125 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 15625.0))))
 (or (and (< ?x255 ?x125) (< ?x125 (+ ?x79 ?x290))) (= ?x125 ?x255)))))))
(assert
 (let ((?x135 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))))
(let ((?x247 (+ (* 1.0 ?x135) 0.0)))
(let ((?x66 (- (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 156250.0)) (* (/ 1.0 10.0) (to_real s0_e0_k1)))))
(let ((?x208 (* 1.0 ?x66)))
(let ((?x217 (- (+ (* (/ 1.0 2.0) xi0) (/ 18028.0 78125.0)) (* (/ 1.0 10.0) (to_real s0_e0_k0)))))
(let ((?x227 (* 1.0 ?x217)))
(let (($x286 (and (and (<= ?x227 ?x247) (<= (- ?x227) ?x247)) (and (<= ?x208 ?x247) (<= (- ?x208) ?x247)))))
(let (($x95 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x52 (or (not $x95) (not $x286))))
(or (not (and $x95 $x95)) $x52 $x52)))))))))))
(check-sat)
