; relcheck query c.acasr.step:00:u0:e3:coord0:-
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e3:coord0:-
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(declare-fun s_e3_k0 () Int)
(declare-fun s_e3_k1 () Int)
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
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x161 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x161 ?x90) (< ?x90 (+ ?x160 (/ 1.0 2.0)))) (= ?x90 ?x161))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x188 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x188 ?x125) (< ?x125 (+ ?x187 (/ 1.0 2.0)))) (= ?x125 ?x188))))))))
(assert
 (let ((?x220 (to_real s_e2_k0)))
 (let ((?x221 (- ?x220 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x219 (+ 0.0 ?x89)))
 (or (and (< ?x221 ?x219) (< ?x219 (+ ?x220 (/ 1.0 2.0)))) (= ?x219 ?x221))))))))
(assert
 (let ((?x248 (to_real s_e2_k1)))
 (let ((?x249 (- ?x248 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x247 (+ 0.0 ?x124)))
 (or (and (< ?x249 ?x247) (< ?x247 (+ ?x248 (/ 1.0 2.0)))) (= ?x247 ?x249))))))))
(assert
 (let ((?x280 (to_real s_e3_k0)))
 (let ((?x281 (- ?x280 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x219 (+ 0.0 ?x89)))
 (or (and (< ?x281 ?x219) (< ?x219 (+ ?x280 (/ 1.0 2.0)))) (= ?x219 ?x281))))))))
(assert
 (let ((?x307 (to_real s_e3_k1)))
 (let ((?x308 (- ?x307 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x247 (+ 0.0 ?x124)))
 (or (and (< ?x308 ?x247) (< ?x247 (+ ?x307 (/ 1.0 2.0)))) (= ?x247 ?x308))))))))
(assert
 (let (($x336 (and (and (>= s_e3_k0 0) (<= s_e3_k0 40)) (and (>= s_e3_k1 0) (<= s_e3_k1 40)))))
 (let (($x277 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216 $x277 $x336))))))
(assert
 (let ((?x78 (* (/ 1.0 2.0) eps)))
(let ((?x167 (+ (+ (/ 1.0 200.0) 0.0) ?x78)))
(let ((?x169 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x339 (> (- ?x169) ?x167)))
(let (($x110 (or $x339)))
(and $x110)))))))
(check-sat)
