; relcheck query c.acasr.step:run:u2:e0:coord0:-
; expected status: unsat
; mode run, abstract input ['1/50'], piece e0:coord0:-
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x94 (to_real s_e0_k0)))
 (let ((?x95 (- ?x94 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x92 (* (/ 1.0 10.0) ?x33)))
 (let ((?x93 (+ (+ 2.0 (* (/ 1.0 2.0) (to_real c_k0))) ?x92)))
 (or (and (< ?x95 ?x93) (< ?x93 (+ ?x94 (/ 1.0 2.0)))) (= ?x93 ?x95))))))))
(assert
 (let ((?x129 (to_real s_e0_k1)))
 (let ((?x130 (- ?x129 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x127 (* (/ 2.0 5.0) ?x33)))
 (let ((?x128 (+ 1.0 ?x127)))
 (or (and (< ?x130 ?x128) (< ?x128 (+ ?x129 (/ 1.0 2.0)))) (= ?x128 ?x130))))))))
(assert
 (let (($x158 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
 (and $x158)))
(assert
 (let ((?x66 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps))) 0.0)))
(let ((?x166 (+ (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) xi1)) (/ 1.0 50.0))))
(let ((?x94 (to_real s_e0_k0)))
(let ((?x156 (* (/ 1.0 100.0) ?x94)))
(let ((?x81 (* 1.0 (- ?x156 ?x166))))
(let (($x77 (> (- ?x81) ?x66)))
(let (($x79 (or $x77)))
(and $x79)))))))))
(check-sat)
