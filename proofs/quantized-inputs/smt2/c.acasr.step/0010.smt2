; relcheck query c.acasr.step:run:u10:all
; expected status: unsat
; mode run, abstract input ['1/10'], piece all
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
 (let ((?x174 (/ 1.0 200.0)))
 (>= eps ?x174)))
(assert
 (let ((?x101 (+ (* 1.0 eps) 0.0)))
 (let (($x61 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x101)))
 (let ((?x145 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x72 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x101)))
 (let ((?x157 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x157 ?x101) $x72) (and (<= ?x145 ?x101) $x61))))))))
(assert
 (let ((?x65 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x89 (- ?x62 ?x65)))
 (let ((?x149 (+ (* ?x65 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 10.0)))
 (or (and (< ?x89 ?x149) (< ?x149 (+ ?x62 ?x65))) (= ?x149 ?x89)))))))
(assert
 (let ((?x65 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x193 (- ?x77 ?x65)))
 (let ((?x33 (+ (* (/ 2.0 5.0) (to_real c_k1)) 5.0)))
 (or (and (< ?x193 ?x33) (< ?x33 (+ ?x77 ?x65))) (= ?x33 ?x193)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x90 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x162 (+ ?x90 0.0)))
(let ((?x49 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 20.0)))))
(let ((?x83 (* 1.0 ?x49)))
(let ((?x87 (/ 1.0 10.0)))
(let ((?x167 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) (+ (+ (* (/ 1.0 2.0) xi0) (* ?x87 xi1)) ?x87))))
(let ((?x147 (* 1.0 ?x167)))
(let (($x133 (and (and (<= ?x147 ?x162) (<= (- ?x147) ?x162)) (and (<= ?x83 ?x162) (<= (- ?x83) ?x162)))))
(let (($x152 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x152) (not $x133))))))))))))
(check-sat)
