; relcheck query c.acasr.step:run:u4:e0:coord0:+
; expected status: unsat
; mode run, abstract input ['1/25'], piece e0:coord0:+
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
 (let ((?x41 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x41) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x41))))
 (let (($x51 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x41) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x41))))
 (and $x51 $x101)))))
(assert
 (let ((?x93 (to_real s_e0_k0)))
 (let ((?x88 (- ?x93 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x80 (* (/ 1.0 10.0) ?x33)))
 (let ((?x134 (+ (+ 4.0 (* (/ 1.0 2.0) (to_real c_k0))) ?x80)))
 (or (and (< ?x88 ?x134) (< ?x134 (+ ?x93 (/ 1.0 2.0)))) (= ?x134 ?x88))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x100 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x67 (* (/ 2.0 5.0) ?x33)))
 (let ((?x124 (+ 2.0 ?x67)))
 (or (and (< ?x100 ?x124) (< ?x124 (+ ?x126 (/ 1.0 2.0)))) (= ?x124 ?x100))))))))
(assert
 (let (($x155 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
 (and $x155)))
(assert
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps))) 0.0)))
(let ((?x66 (+ (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) xi1)) (/ 1.0 25.0))))
(let ((?x93 (to_real s_e0_k0)))
(let ((?x153 (* (/ 1.0 100.0) ?x93)))
(let ((?x192 (* 1.0 (- ?x153 ?x66))))
(let (($x193 (> ?x192 ?x79)))
(let (($x14 (or $x193)))
(and $x14)))))))))
(check-sat)
