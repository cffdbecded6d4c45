; relcheck query c.acasr.step:01:u0:e0:coord0:-
; expected status: unsat
; mode 01, abstract input ['4/125'], piece e0:coord0:-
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
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x161 (to_real s_e1_k0)))
 (let ((?x162 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x160 (+ 0.0 ?x89)))
 (or (and (< ?x162 ?x160) (< ?x160 (+ ?x161 (/ 1.0 2.0)))) (= ?x160 ?x162))))))))
(assert
 (let ((?x189 (to_real s_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x188 (+ 0.0 ?x124)))
 (or (and (< ?x190 ?x188) (< ?x188 (+ ?x189 (/ 1.0 2.0)))) (= ?x188 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x218))))
(assert
 (let ((?x222 (* (/ 1.0 2.0) eps)))
(let ((?x170 (+ (+ (/ 1.0 200.0) 0.0) ?x222)))
(let ((?x223 (* (/ 1.0 2.0) xi0)))
(let ((?x224 (+ 0.0 ?x223)))
(let ((?x226 (+ ?x224 (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x79 (* 1.0 (- ?x155 ?x226))))
(let (($x74 (> (- ?x79) ?x170)))
(let (($x112 (or $x74)))
(and $x112))))))))))))
(check-sat)
