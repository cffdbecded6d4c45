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
 (let ((?x145 (/ 1.0 200.0)))
 (>= eps ?x145)))
(assert
 (let ((?x156 (+ (* 1.0 eps) 0.0)))
 (let (($x38 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x156)))
 (let ((?x39 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x45 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x156)))
 (let ((?x153 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x153 ?x156) $x45) (and (<= ?x39 ?x156) $x38))))))))
(assert
 (let ((?x103 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x165 (- ?x62 ?x103)))
 (let ((?x71 (+ (* ?x103 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 3.0)))
 (or (and (< ?x165 ?x71) (< ?x71 (+ ?x62 ?x103))) (= ?x71 ?x165)))))))
(assert
 (let ((?x103 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x50 (- ?x77 ?x103)))
 (let ((?x94 (+ (* (/ 2.0 5.0) (to_real c_k1)) (/ 3.0 2.0))))
 (or (and (< ?x50 ?x94) (< ?x94 (+ ?x77 ?x103))) (= ?x94 ?x50)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x97 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x69 (+ ?x97 0.0)))
(let ((?x89 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 3.0 200.0)))))
(let ((?x90 (* 1.0 ?x89)))
(let ((?x64 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 3.0 100.0))))
(let ((?x70 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x64))))
(let (($x57 (and (and (<= ?x70 ?x69) (<= (- ?x70) ?x69)) (and (<= ?x90 ?x69) (<= (- ?x90) ?x69)))))
(let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x157) (not $x57)))))))))))
(check-sat)
