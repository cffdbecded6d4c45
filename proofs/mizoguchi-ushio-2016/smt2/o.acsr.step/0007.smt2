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
 (let ((?x116 (/ 1.0 20.0)))
 (>= eps ?x116)))
(assert
 (let ((?x226 (+ (* 1.0 eps) 0.0)))
 (let (($x323 (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x226)))
 (let ((?x103 (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))))
 (let (($x170 (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x226)))
 (let ((?x252 (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))))
 (and (and (<= ?x252 ?x226) $x170) (and (<= ?x103 ?x226) $x323))))))))
(assert
 (let ((?x151 (/ 1.0 2.0)))
 (let ((?x64 (to_real s0_e0_k0)))
 (let ((?x73 (- ?x64 ?x151)))
 (let ((?x230 (+ (* ?x151 (to_real c_k0)) (/ 36056.0 15625.0))))
 (or (and (< ?x73 ?x230) (< ?x230 (+ ?x64 ?x151))) (= ?x230 ?x73)))))))
(assert
 (let ((?x151 (/ 1.0 2.0)))
 (let ((?x79 (to_real s0_e0_k1)))
 (let ((?x110 (- ?x79 ?x151)))
 (let ((?x167 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 15625.0))))
 (or (and (< ?x110 ?x167) (< ?x167 (+ ?x79 ?x151))) (= ?x167 ?x110)))))))
(assert
 (let ((?x231 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))))
(let ((?x96 (+ (* 1.0 ?x231) 0.0)))
(let ((?x76 (- (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 156250.0)) (* (/ 1.0 10.0) (to_real s0_e0_k1)))))
(let ((?x106 (* 1.0 ?x76)))
(let ((?x80 (- (+ (* (/ 1.0 2.0) xi0) (/ 18028.0 78125.0)) (* (/ 1.0 10.0) (to_real s0_e0_k0)))))
(let ((?x61 (* 1.0 ?x80)))
(let (($x224 (and (and (<= ?x61 ?x96) (<= (- ?x61) ?x96)) (and (<= ?x106 ?x96) (<= (- ?x106) ?x96)))))
(let (($x125 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x203 (not $x125)))
(or $x203 (or $x203 (not $x224)))))))))))))
(check-sat)
