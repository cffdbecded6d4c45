; relcheck query c.acasr.step:run:u10:e0:coord0:-
; expected status: unsat
; mode run, abstract input ['1/10'], piece e0:coord0:-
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
 (let ((?x116 (+ (* 1.0 eps) 0.0)))
 (let (($x11 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x116) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x116))))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x116) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x116))))
 (and $x56 $x11)))))
(assert
 (let ((?x93 (to_real s_e0_k0)))
 (let ((?x114 (- ?x93 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x128 (* (/ 1.0 10.0) ?x33)))
 (let ((?x193 (+ (+ 10.0 (* (/ 1.0 2.0) (to_real c_k0))) ?x128)))
 (or (and (< ?x114 ?x193) (< ?x193 (+ ?x93 (/ 1.0 2.0)))) (= ?x193 ?x114))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x169 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x65 (* (/ 2.0 5.0) ?x33)))
 (let ((?x112 (+ 5.0 ?x65)))
 (or (and (< ?x169 ?x112) (< ?x112 (+ ?x126 (/ 1.0 2.0)))) (= ?x112 ?x169))))))))
(assert
 (let (($x155 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
 (and $x155)))
(assert
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps))) 0.0)))
(let ((?x157 (+ (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) xi1)) (/ 1.0 10.0))))
(let ((?x93 (to_real s_e0_k0)))
(let ((?x153 (* (/ 1.0 100.0) ?x93)))
(let ((?x63 (* 1.0 (- ?x153 ?x157))))
(let (($x173 (> (- ?x63) ?x79)))
(let (($x48 (or $x173)))
(and $x48)))))))))
(check-sat)
