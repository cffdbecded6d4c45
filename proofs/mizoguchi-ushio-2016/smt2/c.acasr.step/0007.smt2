; relcheck query c.acasr.step:11:u1:all
; expected status: unsat
; mode 11, abstract input ['8/125'], piece all
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s_e0_k0 () Int)
(declare-fun s_e0_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (let ((?x172 (/ 1.0 200.0)))
 (>= eps ?x172)))
(assert
 (let ((?x212 (+ (* 1.0 eps) 0.0)))
 (let (($x89 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x212)))
 (let ((?x137 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x205 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x212)))
 (let ((?x104 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x104 ?x212) $x205) (and (<= ?x137 ?x212) $x89))))))))
(assert
 (let ((?x188 (/ 1.0 2.0)))
 (let ((?x64 (to_real s_e0_k0)))
 (let ((?x130 (- ?x64 ?x188)))
 (let ((?x95 (+ (* ?x188 (to_real c_k0)) (/ 72112.0 3125.0))))
 (or (and (< ?x130 ?x95) (< ?x95 (+ ?x64 ?x188))) (= ?x95 ?x130)))))))
(assert
 (let ((?x188 (/ 1.0 2.0)))
 (let ((?x79 (to_real s_e0_k1)))
 (let ((?x62 (- ?x79 ?x188)))
 (let ((?x54 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 78102.0 3125.0))))
 (or (and (< ?x62 ?x54) (< ?x54 (+ ?x79 ?x188))) (= ?x54 ?x62)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40))))
(assert
 (let ((?x229 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps)))))
(let ((?x58 (+ ?x229 0.0)))
(let ((?x178 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 156250.0)))))
(let ((?x217 (* 1.0 ?x178)))
(let ((?x243 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) (+ (* (/ 1.0 2.0) xi0) (/ 18028.0 78125.0)))))
(let ((?x267 (* 1.0 ?x243)))
(let (($x120 (and (and (<= ?x267 ?x58) (<= (- ?x267) ?x58)) (and (<= ?x217 ?x58) (<= (- ?x217) ?x58)))))
(let (($x160 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
(or (not $x160) (not $x120)))))))))))
(check-sat)
