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
 (let ((?x130 (+ (* 1.0 eps) 0.0)))
 (let (($x55 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x130)))
 (let ((?x93 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x163 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x130)))
 (let ((?x137 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x137 ?x130) $x163) (and (<= ?x93 ?x130) $x55))))))))
(assert
 (let ((?x153 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x157 (- ?x62 ?x153)))
 (let ((?x149 (+ (* ?x153 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 2.0)))
 (or (and (< ?x157 ?x149) (< ?x149 (+ ?x62 ?x153))) (= ?x149 ?x157)))))))
(assert
 (let ((?x153 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x40 (- ?x77 ?x153)))
 (let ((?x147 (+ (* (/ 2.0 5.0) (to_real c_k1)) 1.0)))
 (or (and (< ?x40 ?x147) (< ?x147 (+ ?x77 ?x153))) (= ?x147 ?x40)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x165 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x58 (+ ?x165 0.0)))
(let ((?x95 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 100.0)))))
(let ((?x50 (* 1.0 ?x95)))
(let ((?x74 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 1.0 50.0))))
(let ((?x39 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x74))))
(let (($x51 (and (and (<= ?x39 ?x58) (<= (- ?x39) ?x58)) (and (<= ?x50 ?x58) (<= (- ?x50) ?x58)))))
(let (($x146 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x146) (not $x51)))))))))))
(check-sat)
