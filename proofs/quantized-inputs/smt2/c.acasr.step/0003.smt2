; relcheck query c.acasr.step:run:u3:all
; expected status: unsat
; mode run, abstract input ['3/100'], piece all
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
 (let ((?x131 (/ 1.0 200.0)))
 (>= eps ?x131)))
(assert
 (let ((?x97 (+ (* 1.0 eps) 0.0)))
 (let (($x144 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x97)))
 (let ((?x91 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x117 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x97)))
 (let ((?x121 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x121 ?x97) $x117) (and (<= ?x91 ?x97) $x144))))))))
(assert
 (let ((?x166 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x127 (- ?x62 ?x166)))
 (let ((?x160 (+ (* ?x166 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 3.0)))
 (or (and (< ?x127 ?x160) (< ?x160 (+ ?x62 ?x166))) (= ?x160 ?x127)))))))
(assert
 (let ((?x166 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x145 (- ?x77 ?x166)))
 (let ((?x72 (+ (* (/ 2.0 5.0) (to_real c_k1)) (/ 3.0 2.0))))
 (or (and (< ?x145 ?x72) (< ?x72 (+ ?x77 ?x166))) (= ?x72 ?x145)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x55 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x41 (+ ?x55 0.0)))
(let ((?x126 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 3.0 200.0)))))
(let ((?x116 (* 1.0 ?x126)))
(let ((?x123 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 3.0 100.0))))
(let ((?x47 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x123))))
(let (($x163 (and (and (<= ?x47 ?x41) (<= (- ?x47) ?x41)) (and (<= ?x116 ?x41) (<= (- ?x116) ?x41)))))
(let (($x96 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x96) (not $x163)))))))))))
(check-sat)
