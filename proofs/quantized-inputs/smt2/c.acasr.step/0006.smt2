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
 (let ((?x46 (+ (* 1.0 eps) 0.0)))
 (let (($x57 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x46) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x46))))
 (let (($x53 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x46) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x46))))
 (and $x53 $x57)))))
(assert
 (let ((?x93 (to_real s_e0_k0)))
 (let ((?x72 (- ?x93 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x76 (* (/ 1.0 10.0) ?x33)))
 (let ((?x59 (+ (+ 1.0 (* (/ 1.0 2.0) (to_real c_k0))) ?x76)))
 (or (and (< ?x72 ?x59) (< ?x59 (+ ?x93 (/ 1.0 2.0)))) (= ?x59 ?x72))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x180 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x170 (* (/ 2.0 5.0) ?x33)))
 (let ((?x69 (+ (/ 1.0 2.0) ?x170)))
 (or (and (< ?x180 ?x69) (< ?x69 (+ ?x126 (/ 1.0 2.0)))) (= ?x69 ?x180))))))))
(assert
 (let (($x155 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
 (and $x155)))
(assert
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps))) 0.0)))
(let ((?x186 (+ (+ 0.0 (* (/ 2.0 5.0) xi1)) (/ 1.0 200.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x154 (* (/ 1.0 100.0) ?x126)))
(let ((?x133 (* 1.0 (- ?x154 ?x186))))
(let (($x184 (> ?x133 ?x79)))
(let (($x80 (or $x184)))
(and $x80)))))))))
(check-sat)
