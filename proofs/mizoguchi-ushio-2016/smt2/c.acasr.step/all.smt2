; relcheck query c.acasr.step:00:u0:e0:coord0:+
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e0:coord0:+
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x343 (* (/ 1.0 2.0) xi0)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x346 (+ ?x344 (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x169 (* 1.0 (- ?x155 ?x346))))
(let (($x98 (> ?x169 ?x68)))
(let (($x196 (or $x98)))
(and $x196)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e0:coord0:-
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e0:coord0:-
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x343 (* (/ 1.0 2.0) xi0)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x346 (+ ?x344 (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x169 (* 1.0 (- ?x155 ?x346))))
(let (($x69 (> (- ?x169) ?x68)))
(let (($x145 (or $x69)))
(and $x145)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e0:coord1:+
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e0:coord1:+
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x347 (* (/ 1.0 4.0) xi1)))
(let ((?x348 (+ 0.0 ?x347)))
(let ((?x350 (+ ?x348 (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x65 (* 1.0 (- ?x156 ?x350))))
(let (($x66 (> ?x65 ?x68)))
(let (($x266 (or $x66)))
(and $x266)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e0:coord1:-
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e0:coord1:-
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x347 (* (/ 1.0 4.0) xi1)))
(let ((?x348 (+ 0.0 ?x347)))
(let ((?x350 (+ ?x348 (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x65 (* 1.0 (- ?x156 ?x350))))
(let (($x77 (> (- ?x65) ?x68)))
(let (($x144 (or $x77)))
(and $x144)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e1:coord0:+
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e1:coord0:+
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x343 (* (/ 1.0 2.0) xi0)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x346 (+ ?x344 (/ 9014.0 78125.0))))
(let ((?x160 (to_real s_e1_k0)))
(let ((?x214 (* (/ 1.0 100.0) ?x160)))
(let ((?x112 (* 1.0 (- ?x214 ?x346))))
(let (($x178 (> ?x112 ?x68)))
(let (($x342 (or $x178)))
(and $x342)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e1:coord0:-
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e1:coord0:-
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x343 (* (/ 1.0 2.0) xi0)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x346 (+ ?x344 (/ 9014.0 78125.0))))
(let ((?x160 (to_real s_e1_k0)))
(let ((?x214 (* (/ 1.0 100.0) ?x160)))
(let ((?x112 (* 1.0 (- ?x214 ?x346))))
(let (($x111 (> (- ?x112) ?x68)))
(let (($x227 (or $x111)))
(and $x227)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e1:coord1:+
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e1:coord1:+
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x347 (* (/ 1.0 4.0) xi1)))
(let ((?x348 (+ 0.0 ?x347)))
(let ((?x350 (+ ?x348 (/ 39051.0 312500.0))))
(let ((?x187 (to_real s_e1_k1)))
(let ((?x215 (* (/ 1.0 100.0) ?x187)))
(let ((?x104 (* 1.0 (- ?x215 ?x350))))
(let (($x236 (> ?x104 ?x68)))
(let (($x103 (or $x236)))
(and $x103)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e1:coord1:-
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e1:coord1:-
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x347 (* (/ 1.0 4.0) xi1)))
(let ((?x348 (+ 0.0 ?x347)))
(let ((?x350 (+ ?x348 (/ 39051.0 312500.0))))
(let ((?x187 (to_real s_e1_k1)))
(let ((?x215 (* (/ 1.0 100.0) ?x187)))
(let ((?x104 (* 1.0 (- ?x215 ?x350))))
(let (($x237 (> (- ?x104) ?x68)))
(let (($x229 (or $x237)))
(and $x229)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e2:coord0:+
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e2:coord0:+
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x231 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x171 (> ?x231 ?x68)))
(let (($x110 (or $x171)))
(and $x110))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e2:coord0:-
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e2:coord0:-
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x231 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x194 (> (- ?x231) ?x68)))
(let (($x170 (or $x194)))
(and $x170))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e2:coord1:+
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e2:coord1:+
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x176 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x255 (> ?x176 ?x68)))
(let (($x264 (or $x255)))
(and $x264))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e2:coord1:-
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e2:coord1:-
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x176 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x325 (> (- ?x176) ?x68)))
(let (($x266 (or $x325)))
(and $x266))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e3:coord0:+
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e3:coord0:+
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x196 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x229 (> ?x196 ?x68)))
(let (($x77 (or $x229)))
(and $x77))))))
(check-sat)

(reset)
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x196 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x230 (> (- ?x196) ?x68)))
(let (($x265 (or $x230)))
(and $x265))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e3:coord1:+
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e3:coord1:+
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x112 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x264 (> ?x112 ?x68)))
(let (($x110 (or $x264)))
(and $x110))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e3:coord1:-
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e3:coord1:-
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x112 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x69 (> (- ?x112) ?x68)))
(let (($x111 (or $x69)))
(and $x111))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e0:coord0:+
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e0:coord0:+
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
 (let ((?x98 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x343 (* (/ 1.0 2.0) xi0)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x346 (+ ?x344 (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x110 (* 1.0 (- ?x155 ?x346))))
(let (($x111 (> ?x110 ?x98)))
(let (($x69 (or $x111)))
(and $x69)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e0:coord0:-
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e0:coord0:-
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
 (let ((?x98 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x343 (* (/ 1.0 2.0) xi0)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x346 (+ ?x344 (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x110 (* 1.0 (- ?x155 ?x346))))
(let (($x290 (> (- ?x110) ?x98)))
(let (($x177 (or $x290)))
(and $x177)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e0:coord1:+
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e0:coord1:+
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
 (let ((?x98 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x347 (* (/ 1.0 4.0) xi1)))
(let ((?x348 (+ 0.0 ?x347)))
(let ((?x350 (+ ?x348 (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x102 (* 1.0 (- ?x156 ?x350))))
(let (($x323 (> ?x102 ?x98)))
(let (($x287 (or $x323)))
(and $x287)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e0:coord1:-
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e0:coord1:-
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
 (let ((?x98 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x347 (* (/ 1.0 4.0) xi1)))
(let ((?x348 (+ 0.0 ?x347)))
(let ((?x350 (+ ?x348 (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x102 (* 1.0 (- ?x156 ?x350))))
(let (($x325 (> (- ?x102) ?x98)))
(let (($x171 (or $x325)))
(and $x171)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e1:coord0:+
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e1:coord0:+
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
 (let ((?x98 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x343 (* (/ 1.0 2.0) xi0)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x346 (+ ?x344 (/ 18028.0 78125.0))))
(let ((?x160 (to_real s_e1_k0)))
(let ((?x214 (* (/ 1.0 100.0) ?x160)))
(let ((?x257 (* 1.0 (- ?x214 ?x346))))
(let (($x205 (> ?x257 ?x98)))
(let (($x342 (or $x205)))
(and $x342)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e1:coord0:-
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e1:coord0:-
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
 (let ((?x98 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x343 (* (/ 1.0 2.0) xi0)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x346 (+ ?x344 (/ 18028.0 78125.0))))
(let ((?x160 (to_real s_e1_k0)))
(let ((?x214 (* (/ 1.0 100.0) ?x160)))
(let ((?x257 (* 1.0 (- ?x214 ?x346))))
(let (($x136 (> (- ?x257) ?x98)))
(let (($x170 (or $x136)))
(and $x170)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e1:coord1:+
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e1:coord1:+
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
 (let ((?x98 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x347 (* (/ 1.0 4.0) xi1)))
(let ((?x348 (+ 0.0 ?x347)))
(let ((?x350 (+ ?x348 (/ 39051.0 156250.0))))
(let ((?x187 (to_real s_e1_k1)))
(let ((?x215 (* (/ 1.0 100.0) ?x187)))
(let ((?x104 (* 1.0 (- ?x215 ?x350))))
(let (($x103 (> ?x104 ?x98)))
(let (($x238 (or $x103)))
(and $x238)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e1:coord1:-
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e1:coord1:-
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
 (let ((?x98 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x347 (* (/ 1.0 4.0) xi1)))
(let ((?x348 (+ 0.0 ?x347)))
(let ((?x350 (+ ?x348 (/ 39051.0 156250.0))))
(let ((?x187 (to_real s_e1_k1)))
(let ((?x215 (* (/ 1.0 100.0) ?x187)))
(let ((?x104 (* 1.0 (- ?x215 ?x350))))
(let (($x66 (> (- ?x104) ?x98)))
(let (($x111 (or $x66)))
(and $x111)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e2:coord0:+
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e2:coord0:+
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
 (let ((?x98 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x137 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x323 (> ?x137 ?x98)))
(let (($x176 (or $x323)))
(and $x176))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e2:coord0:-
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e2:coord0:-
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
 (let ((?x98 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x137 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x291 (> (- ?x137) ?x98)))
(let (($x230 (or $x291)))
(and $x230))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e2:coord1:+
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e2:coord1:+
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
 (let ((?x98 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x339 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x236 (> ?x339 ?x98)))
(let (($x229 (or $x236)))
(and $x229))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e2:coord1:-
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e2:coord1:-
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
 (let ((?x98 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x339 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x290 (> (- ?x339) ?x98)))
(let (($x287 (or $x290)))
(and $x287))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e3:coord0:+
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e3:coord0:+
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
 (let ((?x98 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x289 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x111 (> ?x289 ?x98)))
(let (($x70 (or $x111)))
(and $x70))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e3:coord0:-
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e3:coord0:-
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
 (let ((?x98 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x289 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x77 (> (- ?x289) ?x98)))
(let (($x231 (or $x77)))
(and $x231))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e3:coord1:+
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e3:coord1:+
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
 (let ((?x98 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x257 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x229 (> ?x257 ?x98)))
(let (($x176 (or $x229)))
(and $x176))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e3:coord1:-
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e3:coord1:-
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
 (let ((?x98 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x257 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x342 (> (- ?x257) ?x98)))
(let (($x136 (or $x342)))
(and $x136))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u0:e0:coord0:+
; expected status: unsat
; mode 01, abstract input ['4/125'], piece e0:coord0:+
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
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x223 (* (/ 1.0 2.0) xi0)))
(let ((?x224 (+ 0.0 ?x223)))
(let ((?x226 (+ ?x224 (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x198 (* 1.0 (- ?x155 ?x226))))
(let (($x74 (> ?x198 ?x79)))
(let (($x70 (or $x74)))
(and $x70)))))))))))
(check-sat)

(reset)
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
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x223 (* (/ 1.0 2.0) xi0)))
(let ((?x224 (+ 0.0 ?x223)))
(let ((?x226 (+ ?x224 (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x198 (* 1.0 (- ?x155 ?x226))))
(let (($x103 (> (- ?x198) ?x79)))
(let (($x172 (or $x103)))
(and $x172)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u0:e0:coord1:+
; expected status: unsat
; mode 01, abstract input ['4/125'], piece e0:coord1:+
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
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x227 (* (/ 1.0 4.0) xi1)))
(let ((?x228 (+ 0.0 ?x227)))
(let ((?x230 (+ ?x228 (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x135 (* 1.0 (- ?x156 ?x230))))
(let (($x136 (> ?x135 ?x79)))
(let (($x233 (or $x136)))
(and $x233)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u0:e0:coord1:-
; expected status: unsat
; mode 01, abstract input ['4/125'], piece e0:coord1:-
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
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x227 (* (/ 1.0 4.0) xi1)))
(let ((?x228 (+ 0.0 ?x227)))
(let ((?x230 (+ ?x228 (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x135 (* 1.0 (- ?x156 ?x230))))
(let (($x69 (> (- ?x135) ?x79)))
(let (($x171 (or $x69)))
(and $x171)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u0:e1:coord0:+
; expected status: unsat
; mode 01, abstract input ['4/125'], piece e1:coord0:+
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
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x100 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x236 (> ?x100 ?x79)))
(let (($x80 (or $x236)))
(and $x80))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u0:e1:coord0:-
; expected status: unsat
; mode 01, abstract input ['4/125'], piece e1:coord0:-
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
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x100 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x77 (> (- ?x100) ?x79)))
(let (($x110 (or $x77)))
(and $x110))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u0:e1:coord1:+
; expected status: unsat
; mode 01, abstract input ['4/125'], piece e1:coord1:+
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
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x238 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x220 (> ?x238 ?x79)))
(let (($x102 (or $x220)))
(and $x102))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u0:e1:coord1:-
; expected status: unsat
; mode 01, abstract input ['4/125'], piece e1:coord1:-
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
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x238 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x221 (> (- ?x238) ?x79)))
(let (($x104 (or $x221)))
(and $x104))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u1:e0:coord0:+
; expected status: unsat
; mode 01, abstract input ['8/125'], piece e0:coord0:+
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
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x223 (* (/ 1.0 2.0) xi0)))
(let ((?x224 (+ 0.0 ?x223)))
(let ((?x226 (+ ?x224 (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x102 (* 1.0 (- ?x155 ?x226))))
(let (($x103 (> ?x102 ?x79)))
(let (($x67 (or $x103)))
(and $x67)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u1:e0:coord0:-
; expected status: unsat
; mode 01, abstract input ['8/125'], piece e0:coord0:-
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
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x223 (* (/ 1.0 2.0) xi0)))
(let ((?x224 (+ 0.0 ?x223)))
(let ((?x226 (+ ?x224 (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x102 (* 1.0 (- ?x155 ?x226))))
(let (($x198 (> (- ?x102) ?x79)))
(let (($x177 (or $x198)))
(and $x177)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u1:e0:coord1:+
; expected status: unsat
; mode 01, abstract input ['8/125'], piece e0:coord1:+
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
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x227 (* (/ 1.0 4.0) xi1)))
(let ((?x228 (+ 0.0 ?x227)))
(let ((?x230 (+ ?x228 (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x69 (* 1.0 (- ?x156 ?x230))))
(let (($x70 (> ?x69 ?x79)))
(let (($x233 (or $x70)))
(and $x233)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u1:e0:coord1:-
; expected status: unsat
; mode 01, abstract input ['8/125'], piece e0:coord1:-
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
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x227 (* (/ 1.0 4.0) xi1)))
(let ((?x228 (+ 0.0 ?x227)))
(let ((?x230 (+ ?x228 (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x69 (* 1.0 (- ?x156 ?x230))))
(let (($x66 (> (- ?x69) ?x79)))
(let (($x232 (or $x66)))
(and $x232)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u1:e1:coord0:+
; expected status: unsat
; mode 01, abstract input ['8/125'], piece e1:coord0:+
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
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x136 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x236 (> ?x136 ?x79)))
(let (($x80 (or $x236)))
(and $x80))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u1:e1:coord0:-
; expected status: unsat
; mode 01, abstract input ['8/125'], piece e1:coord0:-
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
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x136 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x172 (> (- ?x136) ?x79)))
(let (($x137 (or $x172)))
(and $x137))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u1:e1:coord1:+
; expected status: unsat
; mode 01, abstract input ['8/125'], piece e1:coord1:+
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
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x238 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x237 (> ?x238 ?x79)))
(let (($x104 (or $x237)))
(and $x104))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u1:e1:coord1:-
; expected status: unsat
; mode 01, abstract input ['8/125'], piece e1:coord1:-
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
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x238 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x207 (> (- ?x238) ?x79)))
(let (($x74 (or $x207)))
(and $x74))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u0:e0:coord0:+
; expected status: unsat
; mode 10, abstract input ['4/125'], piece e0:coord0:+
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
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x78 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x224 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x80 (* 1.0 (- ?x155 ?x224))))
(let (($x170 (> ?x80 ?x78)))
(let (($x103 (or $x170)))
(and $x103)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u0:e0:coord0:-
; expected status: unsat
; mode 10, abstract input ['4/125'], piece e0:coord0:-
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
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x78 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x224 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x80 (* 1.0 (- ?x155 ?x224))))
(let (($x196 (> (- ?x80) ?x78)))
(let (($x198 (or $x196)))
(and $x198)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u0:e0:coord1:+
; expected status: unsat
; mode 10, abstract input ['4/125'], piece e0:coord1:+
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
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x78 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x228 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x176 (* 1.0 (- ?x156 ?x228))))
(let (($x177 (> ?x176 ?x78)))
(let (($x67 (or $x177)))
(and $x67)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u0:e0:coord1:-
; expected status: unsat
; mode 10, abstract input ['4/125'], piece e0:coord1:-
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
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x78 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x228 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x176 (* 1.0 (- ?x156 ?x228))))
(let (($x102 (> (- ?x176) ?x78)))
(let (($x197 (or $x102)))
(and $x197)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u0:e1:coord0:+
; expected status: unsat
; mode 10, abstract input ['4/125'], piece e1:coord0:+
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
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x78 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x224 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x160 (to_real s_e1_k0)))
(let ((?x214 (* (/ 1.0 100.0) ?x160)))
(let ((?x70 (* 1.0 (- ?x214 ?x224))))
(let (($x203 (> ?x70 ?x78)))
(let (($x79 (or $x203)))
(and $x79)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u0:e1:coord0:-
; expected status: unsat
; mode 10, abstract input ['4/125'], piece e1:coord0:-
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
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x78 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x224 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x160 (to_real s_e1_k0)))
(let ((?x214 (* (/ 1.0 100.0) ?x160)))
(let ((?x70 (* 1.0 (- ?x214 ?x224))))
(let (($x205 (> (- ?x70) ?x78)))
(let (($x112 (or $x205)))
(and $x112)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u0:e1:coord1:+
; expected status: unsat
; mode 10, abstract input ['4/125'], piece e1:coord1:+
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
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x78 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x228 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x187 (to_real s_e1_k1)))
(let ((?x215 (* (/ 1.0 100.0) ?x187)))
(let ((?x230 (* 1.0 (- ?x215 ?x228))))
(let (($x236 (> ?x230 ?x78)))
(let (($x178 (or $x236)))
(and $x178)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u0:e1:coord1:-
; expected status: unsat
; mode 10, abstract input ['4/125'], piece e1:coord1:-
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
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x78 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x228 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x187 (to_real s_e1_k1)))
(let ((?x215 (* (/ 1.0 100.0) ?x187)))
(let ((?x230 (* 1.0 (- ?x215 ?x228))))
(let (($x67 (> (- ?x230) ?x78)))
(let (($x218 (or $x67)))
(and $x218)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u1:e0:coord0:+
; expected status: unsat
; mode 10, abstract input ['8/125'], piece e0:coord0:+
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x224 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x82 (* 1.0 (- ?x155 ?x224))))
(let (($x78 (> ?x82 ?x68)))
(let (($x198 (or $x78)))
(and $x198)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u1:e0:coord0:-
; expected status: unsat
; mode 10, abstract input ['8/125'], piece e0:coord0:-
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x224 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x82 (* 1.0 (- ?x155 ?x224))))
(let (($x80 (> (- ?x82) ?x68)))
(let (($x64 (or $x80)))
(and $x64)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u1:e0:coord1:+
; expected status: unsat
; mode 10, abstract input ['8/125'], piece e0:coord1:+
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x228 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x103 (* 1.0 (- ?x156 ?x228))))
(let (($x104 (> ?x103 ?x68)))
(let (($x218 (or $x104)))
(and $x218)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u1:e0:coord1:-
; expected status: unsat
; mode 10, abstract input ['8/125'], piece e0:coord1:-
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x228 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x103 (* 1.0 (- ?x156 ?x228))))
(let (($x197 (> (- ?x103) ?x68)))
(let (($x230 (or $x197)))
(and $x230)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u1:e1:coord0:+
; expected status: unsat
; mode 10, abstract input ['8/125'], piece e1:coord0:+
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x224 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x160 (to_real s_e1_k0)))
(let ((?x214 (* (/ 1.0 100.0) ?x160)))
(let ((?x178 (* 1.0 (- ?x214 ?x224))))
(let (($x135 (> ?x178 ?x68)))
(let (($x81 (or $x135)))
(and $x81)))))))))
(check-sat)

(reset)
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x224 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x160 (to_real s_e1_k0)))
(let ((?x214 (* (/ 1.0 100.0) ?x160)))
(let ((?x178 (* 1.0 (- ?x214 ?x224))))
(let (($x100 (> (- ?x178) ?x68)))
(let (($x69 (or $x100)))
(and $x69)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u1:e1:coord1:+
; expected status: unsat
; mode 10, abstract input ['8/125'], piece e1:coord1:+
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x228 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x187 (to_real s_e1_k1)))
(let ((?x215 (* (/ 1.0 100.0) ?x187)))
(let ((?x219 (* 1.0 (- ?x215 ?x228))))
(let (($x236 (> ?x219 ?x68)))
(let (($x196 (or $x236)))
(and $x196)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u1:e1:coord1:-
; expected status: unsat
; mode 10, abstract input ['8/125'], piece e1:coord1:-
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
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x228 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x187 (to_real s_e1_k1)))
(let ((?x215 (* (/ 1.0 100.0) ?x187)))
(let ((?x219 (* 1.0 (- ?x215 ?x228))))
(let (($x218 (> (- ?x219) ?x68)))
(let (($x78 (or $x218)))
(and $x78)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:11:u0:e0:coord0:+
; expected status: unsat
; mode 11, abstract input ['4/125'], piece e0:coord0:+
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
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x65 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x163 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x67 (* 1.0 (- ?x155 ?x163))))
(let (($x135 (> ?x67 ?x65)))
(let (($x144 (or $x135)))
(and $x144)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:11:u0:e0:coord0:-
; expected status: unsat
; mode 11, abstract input ['4/125'], piece e0:coord0:-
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
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x65 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x163 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x67 (* 1.0 (- ?x155 ?x163))))
(let (($x137 (> (- ?x67) ?x65)))
(let (($x175 (or $x137)))
(and $x175)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:11:u0:e0:coord1:+
; expected status: unsat
; mode 11, abstract input ['4/125'], piece e0:coord1:+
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
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x65 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x167 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x82 (* 1.0 (- ?x156 ?x167))))
(let (($x74 (> ?x82 ?x65)))
(let (($x111 (or $x74)))
(and $x111)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:11:u0:e0:coord1:-
; expected status: unsat
; mode 11, abstract input ['4/125'], piece e0:coord1:-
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
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x65 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x167 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x82 (* 1.0 (- ?x156 ?x167))))
(let (($x143 (> (- ?x82) ?x65)))
(let (($x174 (or $x143)))
(and $x174)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:11:u1:e0:coord0:+
; expected status: unsat
; mode 11, abstract input ['8/125'], piece e0:coord0:+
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
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x66 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x163 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x81 (* 1.0 (- ?x155 ?x163))))
(let (($x82 (> ?x81 ?x66)))
(let (($x78 (or $x82)))
(and $x78)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:11:u1:e0:coord0:-
; expected status: unsat
; mode 11, abstract input ['8/125'], piece e0:coord0:-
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
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x66 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x163 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x81 (* 1.0 (- ?x155 ?x163))))
(let (($x77 (> (- ?x81) ?x66)))
(let (($x175 (or $x77)))
(and $x175)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:11:u1:e0:coord1:+
; expected status: unsat
; mode 11, abstract input ['8/125'], piece e0:coord1:+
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
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x66 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x167 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x101 (* 1.0 (- ?x156 ?x167))))
(let (($x102 (> ?x101 ?x66)))
(let (($x143 (or $x102)))
(and $x143)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:11:u1:e0:coord1:-
; expected status: unsat
; mode 11, abstract input ['8/125'], piece e0:coord1:-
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
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x66 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x167 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x101 (* 1.0 (- ?x156 ?x167))))
(let (($x100 (> (- ?x101) ?x66)))
(let (($x181 (or $x100)))
(and $x181)))))))))
(check-sat)

