; relcheck query o.acsr.step:10:u0:all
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
 (let ((?x151 (/ 1.0 20.0)))
 (>= eps ?x151)))
(assert
 (let ((?x47 (+ (* 1.0 eps) 0.0)))
 (let (($x250 (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x47)))
 (let ((?x237 (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))))
 (let (($x247 (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x47)))
 (let ((?x219 (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))))
 (and (and (<= ?x219 ?x47) $x247) (and (<= ?x237 ?x47) $x250))))))))
(assert
 (let ((?x123 (/ 1.0 2.0)))
 (let ((?x64 (to_real s0_e0_k0)))
 (let ((?x181 (- ?x64 ?x123)))
 (let ((?x106 (+ (* ?x123 (to_real c_k0)) (/ 18028.0 15625.0))))
 (or (and (< ?x181 ?x106) (< ?x106 (+ ?x64 ?x123))) (= ?x106 ?x181)))))))
(assert
 (let ((?x123 (/ 1.0 2.0)))
 (let ((?x79 (to_real s0_e0_k1)))
 (let ((?x98 (- ?x79 ?x123)))
 (let ((?x184 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 31250.0))))
 (or (and (< ?x98 ?x184) (< ?x184 (+ ?x79 ?x123))) (= ?x184 ?x98)))))))
(assert
 (let ((?x201 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))))
(let ((?x224 (+ (* 1.0 ?x201) 0.0)))
(let ((?x238 (- (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 312500.0)) (* (/ 1.0 10.0) (to_real s0_e0_k1)))))
(let ((?x190 (* 1.0 ?x238)))
(let ((?x223 (- (+ (* (/ 1.0 2.0) xi0) (/ 9014.0 78125.0)) (* (/ 1.0 10.0) (to_real s0_e0_k0)))))
(let ((?x215 (* 1.0 ?x223)))
(let (($x216 (and (and (<= ?x215 ?x224) (<= (- ?x215) ?x224)) (and (<= ?x190 ?x224) (<= (- ?x190) ?x224)))))
(let (($x146 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x125 (or (not $x146) (not $x216))))
(or (not (and $x146 $x146)) $x125 $x125)))))))))))
(check-sat)
