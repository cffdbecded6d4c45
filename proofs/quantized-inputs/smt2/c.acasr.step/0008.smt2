; relcheck query c.acasr.step:run:u8:all
; expected status: unsat
; mode run, abstract input ['2/25'], piece all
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
 (<= c_k0 30))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 30))
(assert
 (let ((?x144 (/ 1.0 200.0)))
 (>= eps ?x144)))
(assert
 (let ((?x97 (+ (* 1.0 eps) 0.0)))
 (let (($x111 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x97)))
 (let ((?x75 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x95 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x97)))
 (let ((?x88 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x88 ?x97) $x95) (and (<= ?x75 ?x97) $x111))))))))
(assert
 (let ((?x167 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x123 (- ?x62 ?x167)))
 (let ((?x90 (+ (* ?x167 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 8.0)))
 (or (and (< ?x123 ?x90) (< ?x90 (+ ?x62 ?x167))) (= ?x90 ?x123)))))))
(assert
 (let ((?x167 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x48 (- ?x77 ?x167)))
 (let ((?x66 (+ (* (/ 2.0 5.0) (to_real c_k1)) 4.0)))
 (or (and (< ?x48 ?x66) (< ?x66 (+ ?x77 ?x167))) (= ?x66 ?x48)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x73 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x50 (+ ?x73 0.0)))
(let ((?x237 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 25.0)))))
(let ((?x236 (* 1.0 ?x237)))
(let ((?x138 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 2.0 25.0))))
(let ((?x110 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x138))))
(let (($x117 (and (and (<= ?x110 ?x50) (<= (- ?x110) ?x50)) (and (<= ?x236 ?x50) (<= (- ?x236) ?x50)))))
(let (($x170 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x170) (not $x117)))))))))))
(check-sat)
