; relcheck query c.acasr.step:run:u6:all
; expected status: unsat
; mode run, abstract input ['3/50'], piece all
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
 (let ((?x50 (/ 1.0 200.0)))
 (>= eps ?x50)))
(assert
 (let ((?x74 (+ (* 1.0 eps) 0.0)))
 (let (($x64 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x74)))
 (let ((?x44 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x39 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x74)))
 (let ((?x169 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x169 ?x74) $x39) (and (<= ?x44 ?x74) $x64))))))))
(assert
 (let ((?x83 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x89 (- ?x62 ?x83)))
 (let ((?x149 (+ (* ?x83 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 6.0)))
 (or (and (< ?x89 ?x149) (< ?x149 (+ ?x62 ?x83))) (= ?x149 ?x89)))))))
(assert
 (let ((?x83 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x145 (- ?x77 ?x83)))
 (let ((?x60 (+ (* (/ 2.0 5.0) (to_real c_k1)) 3.0)))
 (or (and (< ?x145 ?x60) (< ?x60 (+ ?x77 ?x83))) (= ?x60 ?x145)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x87 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x71 (+ ?x87 0.0)))
(let ((?x81 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 3.0 100.0)))))
(let ((?x78 (* 1.0 ?x81)))
(let ((?x86 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 3.0 50.0))))
(let ((?x124 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x86))))
(let (($x35 (and (and (<= ?x124 ?x71) (<= (- ?x124) ?x71)) (and (<= ?x78 ?x71) (<= (- ?x78) ?x71)))))
(let (($x244 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x244) (not $x35)))))))))))
(check-sat)
