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
 (let ((?x69 (/ 1.0 20.0)))
 (>= eps ?x69)))
(assert
 (let ((?x217 (+ (* 1.0 eps) 0.0)))
 (let (($x155 (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x217)))
 (let ((?x87 (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))))
 (let (($x244 (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x217)))
 (let ((?x299 (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))))
 (and (and (<= ?x299 ?x217) $x244) (and (<= ?x87 ?x217) $x155))))))))
(assert
 (let ((?x243 (/ 1.0 2.0)))
 (let ((?x64 (to_real s0_e0_k0)))
 (let ((?x86 (- ?x64 ?x243)))
 (let ((?x307 (+ (* ?x243 (to_real c_k0)) (/ 36056.0 15625.0))))
 (or (and (< ?x86 ?x307) (< ?x307 (+ ?x64 ?x243))) (= ?x307 ?x86)))))))
(assert
 (let ((?x243 (/ 1.0 2.0)))
 (let ((?x79 (to_real s0_e0_k1)))
 (let ((?x152 (- ?x79 ?x243)))
 (let ((?x124 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 15625.0))))
 (or (and (< ?x152 ?x124) (< ?x124 (+ ?x79 ?x243))) (= ?x124 ?x152)))))))
(assert
 (let ((?x226 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))))
(let ((?x91 (+ (* 1.0 ?x226) 0.0)))
(let ((?x143 (- (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 156250.0)) (* (/ 1.0 10.0) (to_real s0_e0_k1)))))
(let ((?x139 (* 1.0 ?x143)))
(let ((?x157 (- (+ (* (/ 1.0 2.0) xi0) (/ 18028.0 78125.0)) (* (/ 1.0 10.0) (to_real s0_e0_k0)))))
(let ((?x76 (* 1.0 ?x157)))
(let (($x71 (and (and (<= ?x76 ?x91) (<= (- ?x76) ?x91)) (and (<= ?x139 ?x91) (<= (- ?x139) ?x91)))))
(let (($x74 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x63 (or (not $x74) (not $x71))))
(or (not (and $x74 $x74)) $x63 $x63)))))))))))
(check-sat)
