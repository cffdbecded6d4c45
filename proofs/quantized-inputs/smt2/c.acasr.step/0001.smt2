; relcheck query c.acasr.step:run:u1:all
; expected status: unsat
; mode run, abstract input ['1/100'], piece all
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
 (let ((?x93 (/ 1.0 200.0)))
 (>= eps ?x93)))
(assert
 (let ((?x68 (+ (* 1.0 eps) 0.0)))
 (let (($x144 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x68)))
 (let ((?x39 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x115 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x68)))
 (let ((?x64 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x64 ?x68) $x115) (and (<= ?x39 ?x68) $x144))))))))
(assert
 (let ((?x130 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x131 (- ?x62 ?x130)))
 (let ((?x123 (+ (* ?x130 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 1.0)))
 (or (and (< ?x131 ?x123) (< ?x123 (+ ?x62 ?x130))) (= ?x123 ?x131)))))))
(assert
 (let ((?x130 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x173 (- ?x77 ?x130)))
 (let ((?x176 (+ (* (/ 2.0 5.0) (to_real c_k1)) ?x130)))
 (or (and (< ?x173 ?x176) (< ?x176 (+ ?x77 ?x130))) (= ?x176 ?x173)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x119 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x121 (+ ?x119 0.0)))
(let ((?x46 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 200.0)))))
(let ((?x61 (* 1.0 ?x46)))
(let ((?x41 (/ 1.0 100.0)))
(let ((?x50 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) ?x41)))
(let ((?x48 (* 1.0 (- (* ?x41 (to_real s_e0_k0)) ?x50))))
(let (($x108 (and (and (<= ?x48 ?x121) (<= (- ?x48) ?x121)) (and (<= ?x61 ?x121) (<= (- ?x61) ?x121)))))
(let (($x69 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x69) (not $x108))))))))))))
(check-sat)
