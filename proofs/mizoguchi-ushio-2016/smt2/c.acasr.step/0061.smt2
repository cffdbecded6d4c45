; relcheck query c.acasr.step:10:u1:e1:coord0:-
; expected status: unsat
; mode 10, abstract input ['8/125'], piece e1:coord0:-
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
(declare-fun s_e1_k0 () Int)
(declare-fun s_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x92 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 72112.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 78102.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x161 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 72112.0 3125.0) ?x89)))
 (or (and (< ?x161 ?x90) (< ?x90 (+ ?x160 (/ 1.0 2.0)))) (= ?x90 ?x161))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x188 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 78102.0 3125.0) ?x124)))
 (or (and (< ?x188 ?x125) (< ?x125 (+ ?x187 (/ 1.0 2.0)))) (= ?x125 ?x188))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x220 (* (/ 1.0 2.0) eps)))
(let ((?x110 (+ (+ (/ 1.0 200.0) 0.0) ?x220)))
(let ((?x224 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x160 (to_real s_e1_k0)))
(let ((?x214 (* (/ 1.0 100.0) ?x160)))
(let ((?x176 (* 1.0 (- ?x214 ?x224))))
(let (($x67 (> (- ?x176) ?x110)))
(let (($x70 (or $x67)))
(and $x70))))))))))
(check-sat)
