; relcheck query c.acasr.step:run:u7:e0:coord1:+
; expected status: unsat
; mode run, abstract input ['7/100'], piece e0:coord1:+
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
 (let (($x46 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x52) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x52))))
 (let (($x57 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x52) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x52))))
 (and $x57 $x46)))))
(assert
 (let ((?x93 (to_real s_e0_k0)))
 (let ((?x108 (- ?x93 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x172 (* (/ 1.0 10.0) ?x33)))
 (let ((?x157 (+ (+ 7.0 (* (/ 1.0 2.0) (to_real c_k0))) ?x172)))
 (or (and (< ?x108 ?x157) (< ?x157 (+ ?x93 (/ 1.0 2.0)))) (= ?x157 ?x108))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x97 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x175 (* (/ 2.0 5.0) ?x33)))
 (let ((?x99 (+ (/ 7.0 2.0) ?x175)))
 (or (and (< ?x97 ?x99) (< ?x99 (+ ?x126 (/ 1.0 2.0)))) (= ?x99 ?x97))))))))
(assert
 (let (($x155 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
 (and $x155)))
(assert
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps))) 0.0)))
(let ((?x200 (+ (+ 0.0 (* (/ 2.0 5.0) xi1)) (/ 7.0 200.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x154 (* (/ 1.0 100.0) ?x126)))
(let ((?x17 (* 1.0 (- ?x154 ?x200))))
(let (($x63 (> ?x17 ?x79)))
(let (($x193 (or $x63)))
(and $x193)))))))))
(check-sat)
