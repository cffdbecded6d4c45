; relcheck query c.acasr.step:11:u0:all
; expected status: unsat
; mode 11, abstract input ['4/125'], piece all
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
 (let ((?x16 (/ 1.0 200.0)))
 (>= eps ?x16)))
(assert
 (let ((?x19 (+ (* 1.0 eps) 0.0)))
 (let (($x73 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x19)))
 (let ((?x28 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x50 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x19)))
 (let ((?x27 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x27 ?x19) $x50) (and (<= ?x28 ?x19) $x73))))))))
(assert
 (let ((?x55 (/ 1.0 2.0)))
 (let ((?x21 (to_real s_e0_k0)))
 (let ((?x76 (- ?x21 ?x55)))
 (let ((?x43 (+ (* ?x55 (to_real c_k0)) (/ 36056.0 3125.0))))
 (or (and (< ?x76 ?x43) (< ?x43 (+ ?x21 ?x55))) (= ?x43 ?x76)))))))
(assert
 (let ((?x55 (/ 1.0 2.0)))
 (let ((?x57 (to_real s_e0_k1)))
 (let ((?x77 (- ?x57 ?x55)))
 (let ((?x62 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 3125.0))))
 (or (and (< ?x77 ?x62) (< ?x62 (+ ?x57 ?x55))) (= ?x62 ?x77)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40))))
(assert
 (let ((?x246 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps)))))
(let ((?x259 (+ ?x246 0.0)))
(let ((?x100 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 312500.0)))))
(let ((?x95 (* 1.0 ?x100)))
(let ((?x48 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) (+ (* (/ 1.0 2.0) xi0) (/ 9014.0 78125.0)))))
(let ((?x103 (* 1.0 ?x48)))
(let (($x122 (and (and (<= ?x103 ?x259) (<= (- ?x103) ?x259)) (and (<= ?x95 ?x259) (<= (- ?x95) ?x259)))))
(let (($x101 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
(or (not $x101) (not $x122)))))))))))
(check-sat)
