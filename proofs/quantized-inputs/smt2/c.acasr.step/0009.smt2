; relcheck query c.acasr.step:run:u9:all
; expected status: unsat
; mode run, abstract input ['9/100'], piece all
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
 (let ((?x75 (/ 1.0 200.0)))
 (>= eps ?x75)))
(assert
 (let ((?x23 (+ (* 1.0 eps) 0.0)))
 (let (($x65 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x23)))
 (let ((?x33 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x58 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x23)))
 (let ((?x43 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x43 ?x23) $x58) (and (<= ?x33 ?x23) $x65))))))))
(assert
 (let ((?x36 (/ 1.0 2.0)))
 (let ((?x56 (to_real s_e0_k0)))
 (let ((?x37 (- ?x56 ?x36)))
 (let ((?x21 (+ (* ?x36 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 9.0)))
 (or (and (< ?x37 ?x21) (< ?x21 (+ ?x56 ?x36))) (= ?x21 ?x37)))))))
(assert
 (let ((?x36 (/ 1.0 2.0)))
 (let ((?x41 (to_real s_e0_k1)))
 (let ((?x63 (- ?x41 ?x36)))
 (let ((?x59 (+ (* (/ 2.0 5.0) (to_real c_k1)) (/ 9.0 2.0))))
 (or (and (< ?x63 ?x59) (< ?x59 (+ ?x41 ?x36))) (= ?x59 ?x63)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x132 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x151 (+ ?x132 0.0)))
(let ((?x89 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 9.0 200.0)))))
(let ((?x152 (* 1.0 ?x89)))
(let ((?x96 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 9.0 100.0))))
(let ((?x241 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x96))))
(let (($x112 (and (and (<= ?x241 ?x151) (<= (- ?x241) ?x151)) (and (<= ?x152 ?x151) (<= (- ?x152) ?x151)))))
(let (($x102 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x102) (not $x112)))))))))))
(check-sat)
