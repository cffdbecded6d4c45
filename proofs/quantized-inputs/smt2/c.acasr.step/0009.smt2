; relcheck query c.acasr.step:run:u2:e0:coord0:-
; expected status: unsat
; mode run, abstract input ['1/50'], piece e0:coord0:-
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
 (let ((?x49 (+ (* 1.0 eps) 0.0)))
 (let (($x39 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x49) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x49))))
 (let (($x54 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x49) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x49))))
 (and $x54 $x39)))))
(assert
 (let ((?x93 (to_real s_e0_k0)))
 (let ((?x116 (- ?x93 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 10.0) ?x33)))
 (let ((?x28 (+ (+ 2.0 (* (/ 1.0 2.0) (to_real c_k0))) ?x115)))
 (or (and (< ?x116 ?x28) (< ?x28 (+ ?x93 (/ 1.0 2.0)))) (= ?x28 ?x116))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x149 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x142 (* (/ 2.0 5.0) ?x33)))
 (let ((?x139 (+ 1.0 ?x142)))
 (or (and (< ?x149 ?x139) (< ?x139 (+ ?x126 (/ 1.0 2.0)))) (= ?x139 ?x149))))))))
(assert
 (let (($x155 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
 (and $x155)))
(assert
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps))) 0.0)))
(let ((?x188 (+ (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) xi1)) (/ 1.0 50.0))))
(let ((?x93 (to_real s_e0_k0)))
(let ((?x153 (* (/ 1.0 100.0) ?x93)))
(let ((?x186 (* 1.0 (- ?x153 ?x188))))
(let (($x25 (> (- ?x186) ?x79)))
(let (($x129 (or $x25)))
(and $x129)))))))))
(check-sat)
