; relcheck query c.acasr.step:run:u9:e0:coord0:+
; expected status: unsat
; mode run, abstract input ['9/100'], piece e0:coord0:+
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
 (let (($x11 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x52) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x52))))
 (let (($x39 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x52) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x52))))
 (and $x39 $x11)))))
(assert
 (let ((?x93 (to_real s_e0_k0)))
 (let ((?x68 (- ?x93 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x89 (* (/ 1.0 10.0) ?x33)))
 (let ((?x148 (+ (+ 9.0 (* (/ 1.0 2.0) (to_real c_k0))) ?x89)))
 (or (and (< ?x68 ?x148) (< ?x148 (+ ?x93 (/ 1.0 2.0)))) (= ?x148 ?x68))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x27 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x77 (* (/ 2.0 5.0) ?x33)))
 (let ((?x29 (+ (/ 9.0 2.0) ?x77)))
 (or (and (< ?x27 ?x29) (< ?x29 (+ ?x126 (/ 1.0 2.0)))) (= ?x29 ?x27))))))))
(assert
 (let (($x155 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
 (and $x155)))
(assert
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps))) 0.0)))
(let ((?x63 (+ (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) xi1)) (/ 9.0 100.0))))
(let ((?x93 (to_real s_e0_k0)))
(let ((?x153 (* (/ 1.0 100.0) ?x93)))
(let ((?x96 (* 1.0 (- ?x153 ?x63))))
(let (($x130 (> ?x96 ?x79)))
(let (($x20 (or $x130)))
(and $x20)))))))))
(check-sat)
