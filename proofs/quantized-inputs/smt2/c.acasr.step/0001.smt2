; relcheck query c.acasr.step:run:u0:e0:coord0:-
; expected status: unsat
; mode run, abstract input ['0'], piece e0:coord0:-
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x91 (* (/ 1.0 10.0) ?x33)))
 (let ((?x92 (+ (+ 0.0 (* (/ 1.0 2.0) (to_real c_k0))) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 2.0 5.0) ?x33)))
 (let ((?x125 (+ 0.0 ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let (($x155 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
 (and $x155)))
(assert
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps))) 0.0)))
(let ((?x162 (+ (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) xi1)) 0.0)))
(let ((?x93 (to_real s_e0_k0)))
(let ((?x153 (* (/ 1.0 100.0) ?x93)))
(let ((?x142 (* 1.0 (- ?x153 ?x162))))
(let (($x74 (> (- ?x142) ?x79)))
(let (($x174 (or $x74)))
(and $x174)))))))))
(check-sat)
