; relcheck query c.acasr.step:run:u3:e0:coord0:+
; expected status: unsat
; mode run, abstract input ['3/100'], piece e0:coord0:+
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
 (let ((?x52 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x52) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x52))))
 (let (($x55 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x52) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x52))))
 (and $x55 $x101)))))
(assert
 (let ((?x93 (to_real s_e0_k0)))
 (let ((?x98 (- ?x93 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x157 (* (/ 1.0 10.0) ?x33)))
 (let ((?x12 (+ (+ 3.0 (* (/ 1.0 2.0) (to_real c_k0))) ?x157)))
 (or (and (< ?x98 ?x12) (< ?x12 (+ ?x93 (/ 1.0 2.0)))) (= ?x12 ?x98))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x92 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x16 (* (/ 2.0 5.0) ?x33)))
 (let ((?x175 (+ (/ 3.0 2.0) ?x16)))
 (or (and (< ?x92 ?x175) (< ?x175 (+ ?x126 (/ 1.0 2.0)))) (= ?x175 ?x92))))))))
(assert
 (let (($x155 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
 (and $x155)))
(assert
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps))) 0.0)))
(let ((?x192 (+ (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) xi1)) (/ 3.0 100.0))))
(let ((?x93 (to_real s_e0_k0)))
(let ((?x153 (* (/ 1.0 100.0) ?x93)))
(let ((?x188 (* 1.0 (- ?x153 ?x192))))
(let (($x189 (> ?x188 ?x79)))
(let (($x10 (or $x189)))
(and $x10)))))))))
(check-sat)
