; relcheck query o.acsr.step:11:u1:all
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
 (let ((?x244 (/ 1.0 20.0)))
 (>= eps ?x244)))
(assert
 (let ((?x135 (+ (* 1.0 eps) 0.0)))
 (let (($x257 (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x135)))
 (let ((?x184 (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))))
 (let (($x193 (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x135)))
 (let ((?x128 (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))))
 (and (and (<= ?x128 ?x135) $x193) (and (<= ?x184 ?x135) $x257))))))))
(assert
 (let ((?x227 (/ 1.0 2.0)))
 (let ((?x64 (to_real s0_e0_k0)))
 (let ((?x77 (- ?x64 ?x227)))
 (let ((?x299 (+ (* ?x227 (to_real c_k0)) (/ 36056.0 15625.0))))
 (or (and (< ?x77 ?x299) (< ?x299 (+ ?x64 ?x227))) (= ?x299 ?x77)))))))
(assert
 (let ((?x227 (/ 1.0 2.0)))
 (let ((?x79 (to_real s0_e0_k1)))
 (let ((?x204 (- ?x79 ?x227)))
 (let ((?x228 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 15625.0))))
 (or (and (< ?x204 ?x228) (< ?x228 (+ ?x79 ?x227))) (= ?x228 ?x204)))))))
(assert
 (let ((?x243 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))))
(let ((?x219 (+ (* 1.0 ?x243) 0.0)))
(let ((?x123 (- (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 156250.0)) (* (/ 1.0 10.0) (to_real s0_e0_k1)))))
(let ((?x73 (* 1.0 ?x123)))
(let ((?x143 (- (+ (* (/ 1.0 2.0) xi0) (/ 18028.0 78125.0)) (* (/ 1.0 10.0) (to_real s0_e0_k0)))))
(let ((?x181 (* 1.0 ?x143)))
(let (($x75 (and (and (<= ?x181 ?x219) (<= (- ?x181) ?x219)) (and (<= ?x73 ?x219) (<= (- ?x73) ?x219)))))
(let (($x226 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x197 (not $x226)))
(or $x197 (or $x197 (not $x75)))))))))))))
(check-sat)
