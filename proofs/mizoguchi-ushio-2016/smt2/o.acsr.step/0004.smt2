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
 (let ((?x164 (/ 1.0 20.0)))
 (>= eps ?x164)))
(assert
 (let ((?x193 (+ (* 1.0 eps) 0.0)))
 (let (($x157 (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x193)))
 (let ((?x246 (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))))
 (let (($x187 (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x193)))
 (let ((?x40 (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))))
 (and (and (<= ?x40 ?x193) $x187) (and (<= ?x246 ?x193) $x157))))))))
(assert
 (let ((?x60 (/ 1.0 2.0)))
 (let ((?x64 (to_real s0_e0_k0)))
 (let ((?x61 (- ?x64 ?x60)))
 (let ((?x140 (+ (* ?x60 (to_real c_k0)) (/ 18028.0 15625.0))))
 (or (and (< ?x61 ?x140) (< ?x140 (+ ?x64 ?x60))) (= ?x140 ?x61)))))))
(assert
 (let ((?x60 (/ 1.0 2.0)))
 (let ((?x79 (to_real s0_e0_k1)))
 (let ((?x50 (- ?x79 ?x60)))
 (let ((?x136 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 31250.0))))
 (or (and (< ?x50 ?x136) (< ?x136 (+ ?x79 ?x60))) (= ?x136 ?x50)))))))
(assert
 (let ((?x167 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))))
(let ((?x121 (+ (* 1.0 ?x167) 0.0)))
(let ((?x229 (- (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 312500.0)) (* (/ 1.0 10.0) (to_real s0_e0_k1)))))
(let ((?x123 (* 1.0 ?x229)))
(let ((?x182 (- (+ (* (/ 1.0 2.0) xi0) (/ 9014.0 78125.0)) (* (/ 1.0 10.0) (to_real s0_e0_k0)))))
(let ((?x244 (* 1.0 ?x182)))
(let (($x198 (and (and (<= ?x244 ?x121) (<= (- ?x244) ?x121)) (and (<= ?x123 ?x121) (<= (- ?x123) ?x121)))))
(let (($x257 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x124 (or (not $x257) (not $x198))))
(or (not (and $x257 $x257)) $x124 $x124)))))))))))
(check-sat)
