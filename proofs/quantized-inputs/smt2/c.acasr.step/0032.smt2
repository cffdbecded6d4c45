; relcheck query c.acasr.step:run:u8:e0:coord0:+
; expected status: unsat
; mode run, abstract input ['2/25'], piece e0:coord0:+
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
 (let ((?x92 (+ (* 1.0 eps) 0.0)))
 (let (($x46 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x92) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x92))))
 (let (($x55 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x92) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x92))))
 (and $x55 $x46)))))
(assert
 (let ((?x93 (to_real s_e0_k0)))
 (let ((?x80 (- ?x93 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x146 (* (/ 1.0 10.0) ?x33)))
 (let ((?x12 (+ (+ 8.0 (* (/ 1.0 2.0) (to_real c_k0))) ?x146)))
 (or (and (< ?x80 ?x12) (< ?x12 (+ ?x93 (/ 1.0 2.0)))) (= ?x12 ?x80))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x26 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x195 (* (/ 2.0 5.0) ?x33)))
 (let ((?x196 (+ 4.0 ?x195)))
 (or (and (< ?x26 ?x196) (< ?x196 (+ ?x126 (/ 1.0 2.0)))) (= ?x196 ?x26))))))))
(assert
 (let (($x155 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
 (and $x155)))
(assert
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps))) 0.0)))
(let ((?x96 (+ (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) xi1)) (/ 2.0 25.0))))
(let ((?x93 (to_real s_e0_k0)))
(let ((?x153 (* (/ 1.0 100.0) ?x93)))
(let ((?x113 (* 1.0 (- ?x153 ?x96))))
(let (($x199 (> ?x113 ?x79)))
(let (($x124 (or $x199)))
(and $x124)))))))))
(check-sat)
