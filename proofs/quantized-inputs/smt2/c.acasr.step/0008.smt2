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
 (let ((?x95 (/ 1.0 200.0)))
 (>= eps ?x95)))
(assert
 (let ((?x84 (+ (* 1.0 eps) 0.0)))
 (let (($x169 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x84)))
 (let ((?x130 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x41 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x84)))
 (let ((?x51 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x51 ?x84) $x41) (and (<= ?x130 ?x84) $x169))))))))
(assert
 (let ((?x58 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x73 (- ?x62 ?x58)))
 (let ((?x133 (+ (* ?x58 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 8.0)))
 (or (and (< ?x73 ?x133) (< ?x133 (+ ?x62 ?x58))) (= ?x133 ?x73)))))))
(assert
 (let ((?x58 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x54 (- ?x77 ?x58)))
 (let ((?x64 (+ (* (/ 2.0 5.0) (to_real c_k1)) 4.0)))
 (or (and (< ?x54 ?x64) (< ?x64 (+ ?x77 ?x58))) (= ?x64 ?x54)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x37 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x146 (+ ?x37 0.0)))
(let ((?x50 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 25.0)))))
(let ((?x137 (* 1.0 ?x50)))
(let ((?x52 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 2.0 25.0))))
(let ((?x83 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x52))))
(let (($x245 (and (and (<= ?x83 ?x146) (<= (- ?x83) ?x146)) (and (<= ?x137 ?x146) (<= (- ?x137) ?x146)))))
(let (($x60 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x60) (not $x245)))))))))))
(check-sat)
