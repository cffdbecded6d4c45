; relcheck query c.acasr.step:run:u5:e0:coord1:-
; expected status: unsat
; mode run, abstract input ['1/20'], piece e0:coord1:-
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
 (let (($x18 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x52) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x52))))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x52) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x52))))
 (and $x56 $x18)))))
(assert
 (let ((?x93 (to_real s_e0_k0)))
 (let ((?x75 (- ?x93 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x148 (* (/ 1.0 10.0) ?x33)))
 (let ((?x61 (+ (+ 5.0 (* (/ 1.0 2.0) (to_real c_k0))) ?x148)))
 (or (and (< ?x75 ?x61) (< ?x61 (+ ?x93 (/ 1.0 2.0)))) (= ?x61 ?x75))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x116 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x15 (* (/ 2.0 5.0) ?x33)))
 (let ((?x14 (+ (/ 5.0 2.0) ?x15)))
 (or (and (< ?x116 ?x14) (< ?x14 (+ ?x126 (/ 1.0 2.0)))) (= ?x14 ?x116))))))))
(assert
 (let (($x155 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
 (and $x155)))
(assert
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps))) 0.0)))
(let ((?x198 (+ (+ 0.0 (* (/ 2.0 5.0) xi1)) (/ 1.0 40.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x154 (* (/ 1.0 100.0) ?x126)))
(let ((?x110 (* 1.0 (- ?x154 ?x198))))
(let (($x58 (> (- ?x110) ?x79)))
(let (($x17 (or $x58)))
(and $x17)))))))))
(check-sat)
