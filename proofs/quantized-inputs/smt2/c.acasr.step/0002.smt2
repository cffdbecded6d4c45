; relcheck query c.acasr.step:run:u2:all
; expected status: unsat
; mode run, abstract input ['1/50'], piece all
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
 (let ((?x66 (/ 1.0 200.0)))
 (>= eps ?x66)))
(assert
 (let ((?x138 (+ (* 1.0 eps) 0.0)))
 (let (($x54 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x138)))
 (let ((?x93 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x50 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x138)))
 (let ((?x130 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x130 ?x138) $x50) (and (<= ?x93 ?x138) $x54))))))))
(assert
 (let ((?x121 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x96 (- ?x62 ?x121)))
 (let ((?x56 (+ (* ?x121 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 2.0)))
 (or (and (< ?x96 ?x56) (< ?x56 (+ ?x62 ?x121))) (= ?x56 ?x96)))))))
(assert
 (let ((?x121 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x37 (- ?x77 ?x121)))
 (let ((?x108 (+ (* (/ 2.0 5.0) (to_real c_k1)) 1.0)))
 (or (and (< ?x37 ?x108) (< ?x108 (+ ?x77 ?x121))) (= ?x108 ?x37)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x127 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x102 (+ ?x127 0.0)))
(let ((?x33 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 100.0)))))
(let ((?x145 (* 1.0 ?x33)))
(let ((?x39 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 1.0 50.0))))
(let ((?x91 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x39))))
(let (($x236 (and (and (<= ?x91 ?x102) (<= (- ?x91) ?x102)) (and (<= ?x145 ?x102) (<= (- ?x145) ?x102)))))
(let (($x152 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x152) (not $x236)))))))))))
(check-sat)
