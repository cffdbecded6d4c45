; relcheck query c.acasr.step:run:u5:all
; expected status: unsat
; mode run, abstract input ['1/20'], piece all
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
 (let ((?x142 (/ 1.0 200.0)))
 (>= eps ?x142)))
(assert
 (let ((?x41 (+ (* 1.0 eps) 0.0)))
 (let (($x124 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x41)))
 (let ((?x153 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x139 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x41)))
 (let ((?x97 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x97 ?x41) $x139) (and (<= ?x153 ?x41) $x124))))))))
(assert
 (let ((?x169 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x45 (- ?x62 ?x169)))
 (let ((?x68 (+ (* ?x169 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 5.0)))
 (or (and (< ?x45 ?x68) (< ?x68 (+ ?x62 ?x169))) (= ?x68 ?x45)))))))
(assert
 (let ((?x169 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x95 (- ?x77 ?x169)))
 (let ((?x76 (+ (* (/ 2.0 5.0) (to_real c_k1)) (/ 5.0 2.0))))
 (or (and (< ?x95 ?x76) (< ?x76 (+ ?x77 ?x169))) (= ?x76 ?x95)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x89 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x48 (+ ?x89 0.0)))
(let ((?x145 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 40.0)))))
(let ((?x116 (* 1.0 ?x145)))
(let ((?x122 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 1.0 20.0))))
(let ((?x44 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x122))))
(let (($x96 (and (and (<= ?x44 ?x48) (<= (- ?x44) ?x48)) (and (<= ?x116 ?x48) (<= (- ?x116) ?x48)))))
(let (($x133 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x133) (not $x96)))))))))))
(check-sat)
