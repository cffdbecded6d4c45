; relcheck query c.acasr.step:run:u4:all
; expected status: unsat
; mode run, abstract input ['1/25'], piece all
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
 (let ((?x177 (/ 1.0 200.0)))
 (>= eps ?x177)))
(assert
 (let ((?x70 (+ (* 1.0 eps) 0.0)))
 (let (($x92 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x70)))
 (let ((?x83 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x104 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x70)))
 (let ((?x166 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x166 ?x70) $x104) (and (<= ?x83 ?x70) $x92))))))))
(assert
 (let ((?x55 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x41 (- ?x62 ?x55)))
 (let ((?x101 (+ (* ?x55 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 4.0)))
 (or (and (< ?x41 ?x101) (< ?x101 (+ ?x62 ?x55))) (= ?x101 ?x41)))))))
(assert
 (let ((?x55 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x54 (- ?x77 ?x55)))
 (let ((?x64 (+ (* (/ 2.0 5.0) (to_real c_k1)) 2.0)))
 (or (and (< ?x54 ?x64) (< ?x64 (+ ?x77 ?x55))) (= ?x64 ?x54)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x39 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x45 (+ ?x39 0.0)))
(let ((?x162 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 50.0)))))
(let ((?x80 (* 1.0 ?x162)))
(let ((?x121 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 1.0 25.0))))
(let ((?x40 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x121))))
(let (($x161 (and (and (<= ?x40 ?x45) (<= (- ?x40) ?x45)) (and (<= ?x80 ?x45) (<= (- ?x80) ?x45)))))
(let (($x108 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x108) (not $x161)))))))))))
(check-sat)
