; relcheck query c.acasr.step:run:u1:e0:coord1:+
; expected status: unsat
; mode run, abstract input ['1/100'], piece e0:coord1:+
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
 (let ((?x93 (to_real s_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x91 (* (/ 1.0 10.0) ?x33)))
 (let ((?x92 (+ (+ 1.0 (* (/ 1.0 2.0) (to_real c_k0))) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x127 (to_real s_e0_k1)))
 (let ((?x128 (- ?x127 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x125 (* (/ 2.0 5.0) ?x33)))
 (let ((?x126 (+ (/ 1.0 2.0) ?x125)))
 (or (and (< ?x128 ?x126) (< ?x126 (+ ?x127 (/ 1.0 2.0)))) (= ?x126 ?x128))))))))
(assert
 (let (($x156 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
 (and $x156)))
(assert
 (let ((?x78 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps))) 0.0)))
(let ((?x166 (+ (+ 0.0 (* (/ 2.0 5.0) xi1)) (/ 1.0 200.0))))
(let ((?x127 (to_real s_e0_k1)))
(let ((?x155 (* (/ 1.0 100.0) ?x127)))
(let ((?x136 (* 1.0 (- ?x155 ?x166))))
(let (($x137 (> ?x136 ?x78)))
(let (($x114 (or $x137)))
(and $x114)))))))))
(check-sat)
