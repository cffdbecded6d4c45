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
 (let ((?x75 (/ 1.0 200.0)))
 (>= eps ?x75)))
(assert
 (let ((?x65 (+ (* 1.0 eps) 0.0)))
 (let (($x52 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x65)))
 (let ((?x48 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x68 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x65)))
 (let ((?x63 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x63 ?x65) $x68) (and (<= ?x48 ?x65) $x52))))))))
(assert
 (let ((?x56 (/ 1.0 2.0)))
 (let ((?x55 (to_real s_e0_k0)))
 (let ((?x57 (- ?x55 ?x56)))
 (let ((?x25 (+ (* ?x56 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 1.0)))
 (or (and (< ?x57 ?x25) (< ?x25 (+ ?x55 ?x56))) (= ?x25 ?x57)))))))
(assert
 (let ((?x56 (/ 1.0 2.0)))
 (let ((?x33 (to_real s_e0_k1)))
 (let ((?x34 (- ?x33 ?x56)))
 (let ((?x38 (+ (* (/ 2.0 5.0) (to_real c_k1)) ?x56)))
 (or (and (< ?x34 ?x38) (< ?x38 (+ ?x33 ?x56))) (= ?x38 ?x34)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x161 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x163 (+ ?x161 0.0)))
(let ((?x191 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 200.0)))))
(let ((?x104 (* 1.0 ?x191)))
(let ((?x46 (/ 1.0 100.0)))
(let ((?x105 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) ?x46)))
(let ((?x108 (* 1.0 (- (* ?x46 (to_real s_e0_k0)) ?x105))))
(let (($x83 (and (and (<= ?x108 ?x163) (<= (- ?x108) ?x163)) (and (<= ?x104 ?x163) (<= (- ?x104) ?x163)))))
(let (($x153 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x153) (not $x83))))))))))))
(check-sat)
