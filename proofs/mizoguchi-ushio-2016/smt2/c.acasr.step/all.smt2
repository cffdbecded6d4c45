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
(let (($x264 (or $x66)))
(and $x264)))))))))))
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
(let (($x287 (or $x77)))
(and $x287)))))))))))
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
(let ((?x264 (* 1.0 (- ?x214 ?x346))))
(let (($x255 (> ?x264 ?x68)))
(let (($x265 (or $x255)))
(and $x265)))))))))))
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
(let ((?x264 (* 1.0 (- ?x214 ?x346))))
(let (($x266 (> (- ?x264) ?x68)))
(let (($x111 (or $x266)))
(and $x111)))))))))))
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
(let ((?x339 (* 1.0 (- ?x215 ?x350))))
(let (($x259 (> ?x339 ?x68)))
(let (($x137 (or $x259)))
(and $x137)))))))))))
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
(let ((?x339 (* 1.0 (- ?x215 ?x350))))
(let (($x145 (> (- ?x339) ?x68)))
(let (($x194 (or $x145)))
(and $x194)))))))))))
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
(let ((?x137 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x143 (> ?x137 ?x68)))
(let (($x103 (or $x143)))
(and $x103))))))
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
(let ((?x137 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x196 (> (- ?x137) ?x68)))
(let (($x176 (or $x196)))
(and $x176))))))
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
(let ((?x227 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x110 (> ?x227 ?x68)))
(let (($x100 (or $x110)))
(and $x100))))))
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
(let ((?x227 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x111 (> (- ?x227) ?x68)))
(let (($x231 (or $x111)))
(and $x231))))))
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
(let ((?x100 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x238 (> ?x100 ?x68)))
(let (($x177 (or $x238)))
(and $x177))))))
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
(let ((?x100 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x103 (> (- ?x100) ?x68)))
(let (($x298 (or $x103)))
(and $x298))))))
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
(let ((?x171 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x297 (> ?x171 ?x68)))
(let (($x352 (or $x297)))
(and $x352))))))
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
(let ((?x171 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x257 (> (- ?x171) ?x68)))
(let (($x203 (or $x257)))
(and $x203))))))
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
 (let ((?x252 (+ (* 1.0 eps) 0.0)))
 (let (($x125 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x252))))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x252))))
 (and $x226 $x125)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x41 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x41 ?x46) (< ?x46 (+ ?x91 (/ 1.0 2.0)))) (= ?x46 ?x41))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x293 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x293 ?x292) (< ?x292 (+ ?x126 (/ 1.0 2.0)))) (= ?x292 ?x293))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x206 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x206 ?x46) (< ?x46 (+ ?x160 (/ 1.0 2.0)))) (= ?x46 ?x206))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x138 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x138 ?x292) (< ?x292 (+ ?x187 (/ 1.0 2.0)))) (= ?x292 ?x138))))))))
(assert
 (let ((?x220 (to_real s_e2_k0)))
 (let ((?x59 (- ?x220 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x59 ?x76) (< ?x76 (+ ?x220 (/ 1.0 2.0)))) (= ?x76 ?x59))))))))
(assert
 (let ((?x248 (to_real s_e2_k1)))
 (let ((?x323 (- ?x248 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x323 ?x102) (< ?x102 (+ ?x248 (/ 1.0 2.0)))) (= ?x102 ?x323))))))))
(assert
 (let ((?x280 (to_real s_e3_k0)))
 (let ((?x237 (- ?x280 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x237 ?x76) (< ?x76 (+ ?x280 (/ 1.0 2.0)))) (= ?x76 ?x237))))))))
(assert
 (let ((?x307 (to_real s_e3_k1)))
 (let ((?x369 (- ?x307 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x369 ?x102) (< ?x102 (+ ?x307 (/ 1.0 2.0)))) (= ?x102 ?x369))))))))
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
(let ((?x399 (+ ?x344 (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x171 (* 1.0 (- ?x155 ?x399))))
(let (($x230 (> ?x171 ?x68)))
(let (($x320 (or $x230)))
(and $x320)))))))))))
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
 (let ((?x252 (+ (* 1.0 eps) 0.0)))
 (let (($x125 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x252))))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x252))))
 (and $x226 $x125)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x41 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x41 ?x46) (< ?x46 (+ ?x91 (/ 1.0 2.0)))) (= ?x46 ?x41))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x293 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x293 ?x292) (< ?x292 (+ ?x126 (/ 1.0 2.0)))) (= ?x292 ?x293))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x206 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x206 ?x46) (< ?x46 (+ ?x160 (/ 1.0 2.0)))) (= ?x46 ?x206))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x138 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x138 ?x292) (< ?x292 (+ ?x187 (/ 1.0 2.0)))) (= ?x292 ?x138))))))))
(assert
 (let ((?x220 (to_real s_e2_k0)))
 (let ((?x59 (- ?x220 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x59 ?x76) (< ?x76 (+ ?x220 (/ 1.0 2.0)))) (= ?x76 ?x59))))))))
(assert
 (let ((?x248 (to_real s_e2_k1)))
 (let ((?x323 (- ?x248 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x323 ?x102) (< ?x102 (+ ?x248 (/ 1.0 2.0)))) (= ?x102 ?x323))))))))
(assert
 (let ((?x280 (to_real s_e3_k0)))
 (let ((?x237 (- ?x280 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x237 ?x76) (< ?x76 (+ ?x280 (/ 1.0 2.0)))) (= ?x76 ?x237))))))))
(assert
 (let ((?x307 (to_real s_e3_k1)))
 (let ((?x369 (- ?x307 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x369 ?x102) (< ?x102 (+ ?x307 (/ 1.0 2.0)))) (= ?x102 ?x369))))))))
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
(let ((?x399 (+ ?x344 (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x171 (* 1.0 (- ?x155 ?x399))))
(let (($x203 (> (- ?x171) ?x68)))
(let (($x132 (or $x203)))
(and $x132)))))))))))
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
 (let ((?x252 (+ (* 1.0 eps) 0.0)))
 (let (($x125 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x252))))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x252))))
 (and $x226 $x125)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x41 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x41 ?x46) (< ?x46 (+ ?x91 (/ 1.0 2.0)))) (= ?x46 ?x41))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x293 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x293 ?x292) (< ?x292 (+ ?x126 (/ 1.0 2.0)))) (= ?x292 ?x293))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x206 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x206 ?x46) (< ?x46 (+ ?x160 (/ 1.0 2.0)))) (= ?x46 ?x206))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x138 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x138 ?x292) (< ?x292 (+ ?x187 (/ 1.0 2.0)))) (= ?x292 ?x138))))))))
(assert
 (let ((?x220 (to_real s_e2_k0)))
 (let ((?x59 (- ?x220 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x59 ?x76) (< ?x76 (+ ?x220 (/ 1.0 2.0)))) (= ?x76 ?x59))))))))
(assert
 (let ((?x248 (to_real s_e2_k1)))
 (let ((?x323 (- ?x248 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x323 ?x102) (< ?x102 (+ ?x248 (/ 1.0 2.0)))) (= ?x102 ?x323))))))))
(assert
 (let ((?x280 (to_real s_e3_k0)))
 (let ((?x237 (- ?x280 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x237 ?x76) (< ?x76 (+ ?x280 (/ 1.0 2.0)))) (= ?x76 ?x237))))))))
(assert
 (let ((?x307 (to_real s_e3_k1)))
 (let ((?x369 (- ?x307 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x369 ?x102) (< ?x102 (+ ?x307 (/ 1.0 2.0)))) (= ?x102 ?x369))))))))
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
(let ((?x401 (+ ?x348 (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x134 (* 1.0 (- ?x156 ?x401))))
(let (($x208 (> ?x134 ?x68)))
(let (($x12 (or $x208)))
(and $x12)))))))))))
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
 (let ((?x252 (+ (* 1.0 eps) 0.0)))
 (let (($x125 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x252))))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x252))))
 (and $x226 $x125)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x41 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x41 ?x46) (< ?x46 (+ ?x91 (/ 1.0 2.0)))) (= ?x46 ?x41))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x293 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x293 ?x292) (< ?x292 (+ ?x126 (/ 1.0 2.0)))) (= ?x292 ?x293))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x206 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x206 ?x46) (< ?x46 (+ ?x160 (/ 1.0 2.0)))) (= ?x46 ?x206))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x138 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x138 ?x292) (< ?x292 (+ ?x187 (/ 1.0 2.0)))) (= ?x292 ?x138))))))))
(assert
 (let ((?x220 (to_real s_e2_k0)))
 (let ((?x59 (- ?x220 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x59 ?x76) (< ?x76 (+ ?x220 (/ 1.0 2.0)))) (= ?x76 ?x59))))))))
(assert
 (let ((?x248 (to_real s_e2_k1)))
 (let ((?x323 (- ?x248 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x323 ?x102) (< ?x102 (+ ?x248 (/ 1.0 2.0)))) (= ?x102 ?x323))))))))
(assert
 (let ((?x280 (to_real s_e3_k0)))
 (let ((?x237 (- ?x280 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x237 ?x76) (< ?x76 (+ ?x280 (/ 1.0 2.0)))) (= ?x76 ?x237))))))))
(assert
 (let ((?x307 (to_real s_e3_k1)))
 (let ((?x369 (- ?x307 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x369 ?x102) (< ?x102 (+ ?x307 (/ 1.0 2.0)))) (= ?x102 ?x369))))))))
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
(let ((?x401 (+ ?x348 (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x134 (* 1.0 (- ?x156 ?x401))))
(let (($x164 (> (- ?x134) ?x68)))
(let (($x27 (or $x164)))
(and $x27)))))))))))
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
 (let ((?x252 (+ (* 1.0 eps) 0.0)))
 (let (($x125 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x252))))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x252))))
 (and $x226 $x125)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x41 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x41 ?x46) (< ?x46 (+ ?x91 (/ 1.0 2.0)))) (= ?x46 ?x41))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x293 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x293 ?x292) (< ?x292 (+ ?x126 (/ 1.0 2.0)))) (= ?x292 ?x293))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x206 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x206 ?x46) (< ?x46 (+ ?x160 (/ 1.0 2.0)))) (= ?x46 ?x206))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x138 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x138 ?x292) (< ?x292 (+ ?x187 (/ 1.0 2.0)))) (= ?x292 ?x138))))))))
(assert
 (let ((?x220 (to_real s_e2_k0)))
 (let ((?x59 (- ?x220 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x59 ?x76) (< ?x76 (+ ?x220 (/ 1.0 2.0)))) (= ?x76 ?x59))))))))
(assert
 (let ((?x248 (to_real s_e2_k1)))
 (let ((?x323 (- ?x248 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x323 ?x102) (< ?x102 (+ ?x248 (/ 1.0 2.0)))) (= ?x102 ?x323))))))))
(assert
 (let ((?x280 (to_real s_e3_k0)))
 (let ((?x237 (- ?x280 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x237 ?x76) (< ?x76 (+ ?x280 (/ 1.0 2.0)))) (= ?x76 ?x237))))))))
(assert
 (let ((?x307 (to_real s_e3_k1)))
 (let ((?x369 (- ?x307 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x369 ?x102) (< ?x102 (+ ?x307 (/ 1.0 2.0)))) (= ?x102 ?x369))))))))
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
(let ((?x399 (+ ?x344 (/ 18028.0 78125.0))))
(let ((?x160 (to_real s_e1_k0)))
(let ((?x214 (* (/ 1.0 100.0) ?x160)))
(let ((?x12 (* 1.0 (- ?x214 ?x399))))
(let (($x90 (> ?x12 ?x68)))
(let (($x166 (or $x90)))
(and $x166)))))))))))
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
 (let ((?x252 (+ (* 1.0 eps) 0.0)))
 (let (($x125 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x252))))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x252))))
 (and $x226 $x125)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x41 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x41 ?x46) (< ?x46 (+ ?x91 (/ 1.0 2.0)))) (= ?x46 ?x41))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x293 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x293 ?x292) (< ?x292 (+ ?x126 (/ 1.0 2.0)))) (= ?x292 ?x293))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x206 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x206 ?x46) (< ?x46 (+ ?x160 (/ 1.0 2.0)))) (= ?x46 ?x206))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x138 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x138 ?x292) (< ?x292 (+ ?x187 (/ 1.0 2.0)))) (= ?x292 ?x138))))))))
(assert
 (let ((?x220 (to_real s_e2_k0)))
 (let ((?x59 (- ?x220 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x59 ?x76) (< ?x76 (+ ?x220 (/ 1.0 2.0)))) (= ?x76 ?x59))))))))
(assert
 (let ((?x248 (to_real s_e2_k1)))
 (let ((?x323 (- ?x248 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x323 ?x102) (< ?x102 (+ ?x248 (/ 1.0 2.0)))) (= ?x102 ?x323))))))))
(assert
 (let ((?x280 (to_real s_e3_k0)))
 (let ((?x237 (- ?x280 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x237 ?x76) (< ?x76 (+ ?x280 (/ 1.0 2.0)))) (= ?x76 ?x237))))))))
(assert
 (let ((?x307 (to_real s_e3_k1)))
 (let ((?x369 (- ?x307 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x369 ?x102) (< ?x102 (+ ?x307 (/ 1.0 2.0)))) (= ?x102 ?x369))))))))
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
(let ((?x399 (+ ?x344 (/ 18028.0 78125.0))))
(let ((?x160 (to_real s_e1_k0)))
(let ((?x214 (* (/ 1.0 100.0) ?x160)))
(let ((?x12 (* 1.0 (- ?x214 ?x399))))
(let (($x261 (> (- ?x12) ?x68)))
(let (($x319 (or $x261)))
(and $x319)))))))))))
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
 (let ((?x252 (+ (* 1.0 eps) 0.0)))
 (let (($x125 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x252))))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x252))))
 (and $x226 $x125)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x41 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x41 ?x46) (< ?x46 (+ ?x91 (/ 1.0 2.0)))) (= ?x46 ?x41))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x293 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x293 ?x292) (< ?x292 (+ ?x126 (/ 1.0 2.0)))) (= ?x292 ?x293))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x206 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x206 ?x46) (< ?x46 (+ ?x160 (/ 1.0 2.0)))) (= ?x46 ?x206))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x138 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x138 ?x292) (< ?x292 (+ ?x187 (/ 1.0 2.0)))) (= ?x292 ?x138))))))))
(assert
 (let ((?x220 (to_real s_e2_k0)))
 (let ((?x59 (- ?x220 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x59 ?x76) (< ?x76 (+ ?x220 (/ 1.0 2.0)))) (= ?x76 ?x59))))))))
(assert
 (let ((?x248 (to_real s_e2_k1)))
 (let ((?x323 (- ?x248 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x323 ?x102) (< ?x102 (+ ?x248 (/ 1.0 2.0)))) (= ?x102 ?x323))))))))
(assert
 (let ((?x280 (to_real s_e3_k0)))
 (let ((?x237 (- ?x280 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x237 ?x76) (< ?x76 (+ ?x280 (/ 1.0 2.0)))) (= ?x76 ?x237))))))))
(assert
 (let ((?x307 (to_real s_e3_k1)))
 (let ((?x369 (- ?x307 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x369 ?x102) (< ?x102 (+ ?x307 (/ 1.0 2.0)))) (= ?x102 ?x369))))))))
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
(let ((?x401 (+ ?x348 (/ 39051.0 156250.0))))
(let ((?x187 (to_real s_e1_k1)))
(let ((?x215 (* (/ 1.0 100.0) ?x187)))
(let ((?x162 (* 1.0 (- ?x215 ?x401))))
(let (($x165 (> ?x162 ?x68)))
(let (($x22 (or $x165)))
(and $x22)))))))))))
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
 (let ((?x252 (+ (* 1.0 eps) 0.0)))
 (let (($x125 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x252))))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x252))))
 (and $x226 $x125)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x41 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x41 ?x46) (< ?x46 (+ ?x91 (/ 1.0 2.0)))) (= ?x46 ?x41))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x293 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x293 ?x292) (< ?x292 (+ ?x126 (/ 1.0 2.0)))) (= ?x292 ?x293))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x206 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x206 ?x46) (< ?x46 (+ ?x160 (/ 1.0 2.0)))) (= ?x46 ?x206))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x138 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x138 ?x292) (< ?x292 (+ ?x187 (/ 1.0 2.0)))) (= ?x292 ?x138))))))))
(assert
 (let ((?x220 (to_real s_e2_k0)))
 (let ((?x59 (- ?x220 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x59 ?x76) (< ?x76 (+ ?x220 (/ 1.0 2.0)))) (= ?x76 ?x59))))))))
(assert
 (let ((?x248 (to_real s_e2_k1)))
 (let ((?x323 (- ?x248 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x323 ?x102) (< ?x102 (+ ?x248 (/ 1.0 2.0)))) (= ?x102 ?x323))))))))
(assert
 (let ((?x280 (to_real s_e3_k0)))
 (let ((?x237 (- ?x280 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x237 ?x76) (< ?x76 (+ ?x280 (/ 1.0 2.0)))) (= ?x76 ?x237))))))))
(assert
 (let ((?x307 (to_real s_e3_k1)))
 (let ((?x369 (- ?x307 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x369 ?x102) (< ?x102 (+ ?x307 (/ 1.0 2.0)))) (= ?x102 ?x369))))))))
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
(let ((?x401 (+ ?x348 (/ 39051.0 156250.0))))
(let ((?x187 (to_real s_e1_k1)))
(let ((?x215 (* (/ 1.0 100.0) ?x187)))
(let ((?x162 (* 1.0 (- ?x215 ?x401))))
(let (($x260 (> (- ?x162) ?x68)))
(let (($x55 (or $x260)))
(and $x55)))))))))))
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
 (let ((?x252 (+ (* 1.0 eps) 0.0)))
 (let (($x125 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x252))))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x252))))
 (and $x226 $x125)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x41 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x41 ?x46) (< ?x46 (+ ?x91 (/ 1.0 2.0)))) (= ?x46 ?x41))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x293 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x293 ?x292) (< ?x292 (+ ?x126 (/ 1.0 2.0)))) (= ?x292 ?x293))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x206 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x206 ?x46) (< ?x46 (+ ?x160 (/ 1.0 2.0)))) (= ?x46 ?x206))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x138 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x138 ?x292) (< ?x292 (+ ?x187 (/ 1.0 2.0)))) (= ?x292 ?x138))))))))
(assert
 (let ((?x220 (to_real s_e2_k0)))
 (let ((?x59 (- ?x220 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x59 ?x76) (< ?x76 (+ ?x220 (/ 1.0 2.0)))) (= ?x76 ?x59))))))))
(assert
 (let ((?x248 (to_real s_e2_k1)))
 (let ((?x323 (- ?x248 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x323 ?x102) (< ?x102 (+ ?x248 (/ 1.0 2.0)))) (= ?x102 ?x323))))))))
(assert
 (let ((?x280 (to_real s_e3_k0)))
 (let ((?x237 (- ?x280 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x237 ?x76) (< ?x76 (+ ?x280 (/ 1.0 2.0)))) (= ?x76 ?x237))))))))
(assert
 (let ((?x307 (to_real s_e3_k1)))
 (let ((?x369 (- ?x307 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x369 ?x102) (< ?x102 (+ ?x307 (/ 1.0 2.0)))) (= ?x102 ?x369))))))))
(assert
 (let (($x336 (and (and (>= s_e3_k0 0) (<= s_e3_k0 40)) (and (>= s_e3_k1 0) (<= s_e3_k1 40)))))
 (let (($x277 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216 $x277 $x336))))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x22 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x47 (> ?x22 ?x68)))
(let (($x11 (or $x47)))
(and $x11))))))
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
 (let ((?x252 (+ (* 1.0 eps) 0.0)))
 (let (($x125 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x252))))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x252))))
 (and $x226 $x125)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x41 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x41 ?x46) (< ?x46 (+ ?x91 (/ 1.0 2.0)))) (= ?x46 ?x41))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x293 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x293 ?x292) (< ?x292 (+ ?x126 (/ 1.0 2.0)))) (= ?x292 ?x293))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x206 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x206 ?x46) (< ?x46 (+ ?x160 (/ 1.0 2.0)))) (= ?x46 ?x206))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x138 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x138 ?x292) (< ?x292 (+ ?x187 (/ 1.0 2.0)))) (= ?x292 ?x138))))))))
(assert
 (let ((?x220 (to_real s_e2_k0)))
 (let ((?x59 (- ?x220 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x59 ?x76) (< ?x76 (+ ?x220 (/ 1.0 2.0)))) (= ?x76 ?x59))))))))
(assert
 (let ((?x248 (to_real s_e2_k1)))
 (let ((?x323 (- ?x248 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x323 ?x102) (< ?x102 (+ ?x248 (/ 1.0 2.0)))) (= ?x102 ?x323))))))))
(assert
 (let ((?x280 (to_real s_e3_k0)))
 (let ((?x237 (- ?x280 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x237 ?x76) (< ?x76 (+ ?x280 (/ 1.0 2.0)))) (= ?x76 ?x237))))))))
(assert
 (let ((?x307 (to_real s_e3_k1)))
 (let ((?x369 (- ?x307 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x369 ?x102) (< ?x102 (+ ?x307 (/ 1.0 2.0)))) (= ?x102 ?x369))))))))
(assert
 (let (($x336 (and (and (>= s_e3_k0 0) (<= s_e3_k0 40)) (and (>= s_e3_k1 0) (<= s_e3_k1 40)))))
 (let (($x277 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216 $x277 $x336))))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x22 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x18 (> (- ?x22) ?x68)))
(let (($x201 (or $x18)))
(and $x201))))))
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
 (let ((?x252 (+ (* 1.0 eps) 0.0)))
 (let (($x125 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x252))))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x252))))
 (and $x226 $x125)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x41 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x41 ?x46) (< ?x46 (+ ?x91 (/ 1.0 2.0)))) (= ?x46 ?x41))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x293 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x293 ?x292) (< ?x292 (+ ?x126 (/ 1.0 2.0)))) (= ?x292 ?x293))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x206 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x206 ?x46) (< ?x46 (+ ?x160 (/ 1.0 2.0)))) (= ?x46 ?x206))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x138 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x138 ?x292) (< ?x292 (+ ?x187 (/ 1.0 2.0)))) (= ?x292 ?x138))))))))
(assert
 (let ((?x220 (to_real s_e2_k0)))
 (let ((?x59 (- ?x220 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x59 ?x76) (< ?x76 (+ ?x220 (/ 1.0 2.0)))) (= ?x76 ?x59))))))))
(assert
 (let ((?x248 (to_real s_e2_k1)))
 (let ((?x323 (- ?x248 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x323 ?x102) (< ?x102 (+ ?x248 (/ 1.0 2.0)))) (= ?x102 ?x323))))))))
(assert
 (let ((?x280 (to_real s_e3_k0)))
 (let ((?x237 (- ?x280 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x237 ?x76) (< ?x76 (+ ?x280 (/ 1.0 2.0)))) (= ?x76 ?x237))))))))
(assert
 (let ((?x307 (to_real s_e3_k1)))
 (let ((?x369 (- ?x307 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x369 ?x102) (< ?x102 (+ ?x307 (/ 1.0 2.0)))) (= ?x102 ?x369))))))))
(assert
 (let (($x336 (and (and (>= s_e3_k0 0) (<= s_e3_k0 40)) (and (>= s_e3_k1 0) (<= s_e3_k1 40)))))
 (let (($x277 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216 $x277 $x336))))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x384 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x180 (> ?x384 ?x68)))
(let (($x132 (or $x180)))
(and $x132))))))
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
 (let ((?x252 (+ (* 1.0 eps) 0.0)))
 (let (($x125 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x252))))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x252))))
 (and $x226 $x125)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x41 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x41 ?x46) (< ?x46 (+ ?x91 (/ 1.0 2.0)))) (= ?x46 ?x41))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x293 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x293 ?x292) (< ?x292 (+ ?x126 (/ 1.0 2.0)))) (= ?x292 ?x293))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x206 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x206 ?x46) (< ?x46 (+ ?x160 (/ 1.0 2.0)))) (= ?x46 ?x206))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x138 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x138 ?x292) (< ?x292 (+ ?x187 (/ 1.0 2.0)))) (= ?x292 ?x138))))))))
(assert
 (let ((?x220 (to_real s_e2_k0)))
 (let ((?x59 (- ?x220 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x59 ?x76) (< ?x76 (+ ?x220 (/ 1.0 2.0)))) (= ?x76 ?x59))))))))
(assert
 (let ((?x248 (to_real s_e2_k1)))
 (let ((?x323 (- ?x248 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x323 ?x102) (< ?x102 (+ ?x248 (/ 1.0 2.0)))) (= ?x102 ?x323))))))))
(assert
 (let ((?x280 (to_real s_e3_k0)))
 (let ((?x237 (- ?x280 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x237 ?x76) (< ?x76 (+ ?x280 (/ 1.0 2.0)))) (= ?x76 ?x237))))))))
(assert
 (let ((?x307 (to_real s_e3_k1)))
 (let ((?x369 (- ?x307 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x369 ?x102) (< ?x102 (+ ?x307 (/ 1.0 2.0)))) (= ?x102 ?x369))))))))
(assert
 (let (($x336 (and (and (>= s_e3_k0 0) (<= s_e3_k0 40)) (and (>= s_e3_k1 0) (<= s_e3_k1 40)))))
 (let (($x277 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216 $x277 $x336))))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x384 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x319 (> (- ?x384) ?x68)))
(let (($x243 (or $x319)))
(and $x243))))))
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
 (let ((?x252 (+ (* 1.0 eps) 0.0)))
 (let (($x125 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x252))))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x252))))
 (and $x226 $x125)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x41 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x41 ?x46) (< ?x46 (+ ?x91 (/ 1.0 2.0)))) (= ?x46 ?x41))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x293 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x293 ?x292) (< ?x292 (+ ?x126 (/ 1.0 2.0)))) (= ?x292 ?x293))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x206 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x206 ?x46) (< ?x46 (+ ?x160 (/ 1.0 2.0)))) (= ?x46 ?x206))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x138 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x138 ?x292) (< ?x292 (+ ?x187 (/ 1.0 2.0)))) (= ?x292 ?x138))))))))
(assert
 (let ((?x220 (to_real s_e2_k0)))
 (let ((?x59 (- ?x220 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x59 ?x76) (< ?x76 (+ ?x220 (/ 1.0 2.0)))) (= ?x76 ?x59))))))))
(assert
 (let ((?x248 (to_real s_e2_k1)))
 (let ((?x323 (- ?x248 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x323 ?x102) (< ?x102 (+ ?x248 (/ 1.0 2.0)))) (= ?x102 ?x323))))))))
(assert
 (let ((?x280 (to_real s_e3_k0)))
 (let ((?x237 (- ?x280 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x237 ?x76) (< ?x76 (+ ?x280 (/ 1.0 2.0)))) (= ?x76 ?x237))))))))
(assert
 (let ((?x307 (to_real s_e3_k1)))
 (let ((?x369 (- ?x307 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x369 ?x102) (< ?x102 (+ ?x307 (/ 1.0 2.0)))) (= ?x102 ?x369))))))))
(assert
 (let (($x336 (and (and (>= s_e3_k0 0) (<= s_e3_k0 40)) (and (>= s_e3_k1 0) (<= s_e3_k1 40)))))
 (let (($x277 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216 $x277 $x336))))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x132 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x386 (> ?x132 ?x68)))
(let (($x298 (or $x386)))
(and $x298))))))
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
 (let ((?x252 (+ (* 1.0 eps) 0.0)))
 (let (($x125 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x252))))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x252))))
 (and $x226 $x125)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x41 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x41 ?x46) (< ?x46 (+ ?x91 (/ 1.0 2.0)))) (= ?x46 ?x41))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x293 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x293 ?x292) (< ?x292 (+ ?x126 (/ 1.0 2.0)))) (= ?x292 ?x293))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x206 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x206 ?x46) (< ?x46 (+ ?x160 (/ 1.0 2.0)))) (= ?x46 ?x206))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x138 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x138 ?x292) (< ?x292 (+ ?x187 (/ 1.0 2.0)))) (= ?x292 ?x138))))))))
(assert
 (let ((?x220 (to_real s_e2_k0)))
 (let ((?x59 (- ?x220 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x59 ?x76) (< ?x76 (+ ?x220 (/ 1.0 2.0)))) (= ?x76 ?x59))))))))
(assert
 (let ((?x248 (to_real s_e2_k1)))
 (let ((?x323 (- ?x248 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x323 ?x102) (< ?x102 (+ ?x248 (/ 1.0 2.0)))) (= ?x102 ?x323))))))))
(assert
 (let ((?x280 (to_real s_e3_k0)))
 (let ((?x237 (- ?x280 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x237 ?x76) (< ?x76 (+ ?x280 (/ 1.0 2.0)))) (= ?x76 ?x237))))))))
(assert
 (let ((?x307 (to_real s_e3_k1)))
 (let ((?x369 (- ?x307 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x369 ?x102) (< ?x102 (+ ?x307 (/ 1.0 2.0)))) (= ?x102 ?x369))))))))
(assert
 (let (($x336 (and (and (>= s_e3_k0 0) (<= s_e3_k0 40)) (and (>= s_e3_k1 0) (<= s_e3_k1 40)))))
 (let (($x277 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216 $x277 $x336))))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x132 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x11 (> (- ?x132) ?x68)))
(let (($x327 (or $x11)))
(and $x327))))))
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
 (let ((?x252 (+ (* 1.0 eps) 0.0)))
 (let (($x125 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x252))))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x252))))
 (and $x226 $x125)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x41 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x41 ?x46) (< ?x46 (+ ?x91 (/ 1.0 2.0)))) (= ?x46 ?x41))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x293 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x293 ?x292) (< ?x292 (+ ?x126 (/ 1.0 2.0)))) (= ?x292 ?x293))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x206 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x206 ?x46) (< ?x46 (+ ?x160 (/ 1.0 2.0)))) (= ?x46 ?x206))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x138 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x138 ?x292) (< ?x292 (+ ?x187 (/ 1.0 2.0)))) (= ?x292 ?x138))))))))
(assert
 (let ((?x220 (to_real s_e2_k0)))
 (let ((?x59 (- ?x220 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x59 ?x76) (< ?x76 (+ ?x220 (/ 1.0 2.0)))) (= ?x76 ?x59))))))))
(assert
 (let ((?x248 (to_real s_e2_k1)))
 (let ((?x323 (- ?x248 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x323 ?x102) (< ?x102 (+ ?x248 (/ 1.0 2.0)))) (= ?x102 ?x323))))))))
(assert
 (let ((?x280 (to_real s_e3_k0)))
 (let ((?x237 (- ?x280 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x237 ?x76) (< ?x76 (+ ?x280 (/ 1.0 2.0)))) (= ?x76 ?x237))))))))
(assert
 (let ((?x307 (to_real s_e3_k1)))
 (let ((?x369 (- ?x307 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x369 ?x102) (< ?x102 (+ ?x307 (/ 1.0 2.0)))) (= ?x102 ?x369))))))))
(assert
 (let (($x336 (and (and (>= s_e3_k0 0) (<= s_e3_k0 40)) (and (>= s_e3_k1 0) (<= s_e3_k1 40)))))
 (let (($x277 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216 $x277 $x336))))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x21 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x322 (> ?x21 ?x68)))
(let (($x112 (or $x322)))
(and $x112))))))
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
 (let ((?x252 (+ (* 1.0 eps) 0.0)))
 (let (($x125 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x252))))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x252) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x252))))
 (and $x226 $x125)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x41 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x41 ?x46) (< ?x46 (+ ?x91 (/ 1.0 2.0)))) (= ?x46 ?x41))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x293 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x293 ?x292) (< ?x292 (+ ?x126 (/ 1.0 2.0)))) (= ?x292 ?x293))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x206 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x46 (+ (/ 72112.0 3125.0) ?x45)))
 (or (and (< ?x206 ?x46) (< ?x46 (+ ?x160 (/ 1.0 2.0)))) (= ?x46 ?x206))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x138 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x292 (+ (/ 78102.0 3125.0) ?x115)))
 (or (and (< ?x138 ?x292) (< ?x292 (+ ?x187 (/ 1.0 2.0)))) (= ?x292 ?x138))))))))
(assert
 (let ((?x220 (to_real s_e2_k0)))
 (let ((?x59 (- ?x220 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x59 ?x76) (< ?x76 (+ ?x220 (/ 1.0 2.0)))) (= ?x76 ?x59))))))))
(assert
 (let ((?x248 (to_real s_e2_k1)))
 (let ((?x323 (- ?x248 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x323 ?x102) (< ?x102 (+ ?x248 (/ 1.0 2.0)))) (= ?x102 ?x323))))))))
(assert
 (let ((?x280 (to_real s_e3_k0)))
 (let ((?x237 (- ?x280 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x45 (* (/ 1.0 2.0) ?x31)))
 (let ((?x76 (+ 0.0 ?x45)))
 (or (and (< ?x237 ?x76) (< ?x76 (+ ?x280 (/ 1.0 2.0)))) (= ?x76 ?x237))))))))
(assert
 (let ((?x307 (to_real s_e3_k1)))
 (let ((?x369 (- ?x307 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x115 (* (/ 1.0 4.0) ?x33)))
 (let ((?x102 (+ 0.0 ?x115)))
 (or (and (< ?x369 ?x102) (< ?x102 (+ ?x307 (/ 1.0 2.0)))) (= ?x102 ?x369))))))))
(assert
 (let (($x336 (and (and (>= s_e3_k0 0) (<= s_e3_k0 40)) (and (>= s_e3_k1 0) (<= s_e3_k1 40)))))
 (let (($x277 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216 $x277 $x336))))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x21 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x141 (> (- ?x21) ?x68)))
(let (($x57 (or $x141)))
(and $x57))))))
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
 (let ((?x290 (+ (* 1.0 eps) 0.0)))
 (let (($x292 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x290) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x290))))
 (let (($x43 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x290) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x290))))
 (and $x43 $x292)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x251 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x253 (* (/ 1.0 2.0) ?x31)))
 (let ((?x256 (+ (/ 36056.0 3125.0) ?x253)))
 (or (and (< ?x251 ?x256) (< ?x256 (+ ?x91 (/ 1.0 2.0)))) (= ?x256 ?x251))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x358 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x326 (* (/ 1.0 4.0) ?x33)))
 (let ((?x357 (+ (/ 39051.0 3125.0) ?x326)))
 (or (and (< ?x358 ?x357) (< ?x357 (+ ?x126 (/ 1.0 2.0)))) (= ?x357 ?x358))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x117 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x253 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x253)))
 (or (and (< ?x117 ?x73) (< ?x73 (+ ?x160 (/ 1.0 2.0)))) (= ?x73 ?x117))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x234 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x326 (* (/ 1.0 4.0) ?x33)))
 (let ((?x183 (+ 0.0 ?x326)))
 (or (and (< ?x234 ?x183) (< ?x183 (+ ?x187 (/ 1.0 2.0)))) (= ?x183 ?x234))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x343 (* (/ 1.0 2.0) xi0)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x274 (+ ?x344 (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x304 (* 1.0 (- ?x155 ?x274))))
(let (($x305 (> ?x304 ?x68)))
(let (($x334 (or $x305)))
(and $x334)))))))))))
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
 (let ((?x290 (+ (* 1.0 eps) 0.0)))
 (let (($x292 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x290) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x290))))
 (let (($x43 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x290) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x290))))
 (and $x43 $x292)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x251 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x253 (* (/ 1.0 2.0) ?x31)))
 (let ((?x256 (+ (/ 36056.0 3125.0) ?x253)))
 (or (and (< ?x251 ?x256) (< ?x256 (+ ?x91 (/ 1.0 2.0)))) (= ?x256 ?x251))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x358 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x326 (* (/ 1.0 4.0) ?x33)))
 (let ((?x357 (+ (/ 39051.0 3125.0) ?x326)))
 (or (and (< ?x358 ?x357) (< ?x357 (+ ?x126 (/ 1.0 2.0)))) (= ?x357 ?x358))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x117 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x253 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x253)))
 (or (and (< ?x117 ?x73) (< ?x73 (+ ?x160 (/ 1.0 2.0)))) (= ?x73 ?x117))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x234 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x326 (* (/ 1.0 4.0) ?x33)))
 (let ((?x183 (+ 0.0 ?x326)))
 (or (and (< ?x234 ?x183) (< ?x183 (+ ?x187 (/ 1.0 2.0)))) (= ?x183 ?x234))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x343 (* (/ 1.0 2.0) xi0)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x274 (+ ?x344 (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x304 (* 1.0 (- ?x155 ?x274))))
(let (($x279 (> (- ?x304) ?x68)))
(let (($x125 (or $x279)))
(and $x125)))))))))))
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
 (let ((?x290 (+ (* 1.0 eps) 0.0)))
 (let (($x292 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x290) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x290))))
 (let (($x43 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x290) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x290))))
 (and $x43 $x292)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x251 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x253 (* (/ 1.0 2.0) ?x31)))
 (let ((?x256 (+ (/ 36056.0 3125.0) ?x253)))
 (or (and (< ?x251 ?x256) (< ?x256 (+ ?x91 (/ 1.0 2.0)))) (= ?x256 ?x251))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x358 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x326 (* (/ 1.0 4.0) ?x33)))
 (let ((?x357 (+ (/ 39051.0 3125.0) ?x326)))
 (or (and (< ?x358 ?x357) (< ?x357 (+ ?x126 (/ 1.0 2.0)))) (= ?x357 ?x358))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x117 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x253 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x253)))
 (or (and (< ?x117 ?x73) (< ?x73 (+ ?x160 (/ 1.0 2.0)))) (= ?x73 ?x117))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x234 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x326 (* (/ 1.0 4.0) ?x33)))
 (let ((?x183 (+ 0.0 ?x326)))
 (or (and (< ?x234 ?x183) (< ?x183 (+ ?x187 (/ 1.0 2.0)))) (= ?x183 ?x234))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x347 (* (/ 1.0 4.0) xi1)))
(let ((?x348 (+ 0.0 ?x347)))
(let ((?x127 (+ ?x348 (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x332 (* 1.0 (- ?x156 ?x127))))
(let (($x333 (> ?x332 ?x68)))
(let (($x209 (or $x333)))
(and $x209)))))))))))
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
 (let ((?x290 (+ (* 1.0 eps) 0.0)))
 (let (($x292 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x290) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x290))))
 (let (($x43 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x290) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x290))))
 (and $x43 $x292)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x251 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x253 (* (/ 1.0 2.0) ?x31)))
 (let ((?x256 (+ (/ 36056.0 3125.0) ?x253)))
 (or (and (< ?x251 ?x256) (< ?x256 (+ ?x91 (/ 1.0 2.0)))) (= ?x256 ?x251))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x358 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x326 (* (/ 1.0 4.0) ?x33)))
 (let ((?x357 (+ (/ 39051.0 3125.0) ?x326)))
 (or (and (< ?x358 ?x357) (< ?x357 (+ ?x126 (/ 1.0 2.0)))) (= ?x357 ?x358))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x117 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x253 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x253)))
 (or (and (< ?x117 ?x73) (< ?x73 (+ ?x160 (/ 1.0 2.0)))) (= ?x73 ?x117))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x234 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x326 (* (/ 1.0 4.0) ?x33)))
 (let ((?x183 (+ 0.0 ?x326)))
 (or (and (< ?x234 ?x183) (< ?x183 (+ ?x187 (/ 1.0 2.0)))) (= ?x183 ?x234))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x347 (* (/ 1.0 4.0) xi1)))
(let ((?x348 (+ 0.0 ?x347)))
(let ((?x127 (+ ?x348 (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x332 (* 1.0 (- ?x156 ?x127))))
(let (($x280 (> (- ?x332) ?x68)))
(let (($x28 (or $x280)))
(and $x28)))))))))))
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
 (let ((?x290 (+ (* 1.0 eps) 0.0)))
 (let (($x292 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x290) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x290))))
 (let (($x43 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x290) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x290))))
 (and $x43 $x292)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x251 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x253 (* (/ 1.0 2.0) ?x31)))
 (let ((?x256 (+ (/ 36056.0 3125.0) ?x253)))
 (or (and (< ?x251 ?x256) (< ?x256 (+ ?x91 (/ 1.0 2.0)))) (= ?x256 ?x251))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x358 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x326 (* (/ 1.0 4.0) ?x33)))
 (let ((?x357 (+ (/ 39051.0 3125.0) ?x326)))
 (or (and (< ?x358 ?x357) (< ?x357 (+ ?x126 (/ 1.0 2.0)))) (= ?x357 ?x358))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x117 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x253 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x253)))
 (or (and (< ?x117 ?x73) (< ?x73 (+ ?x160 (/ 1.0 2.0)))) (= ?x73 ?x117))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x234 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x326 (* (/ 1.0 4.0) ?x33)))
 (let ((?x183 (+ 0.0 ?x326)))
 (or (and (< ?x234 ?x183) (< ?x183 (+ ?x187 (/ 1.0 2.0)))) (= ?x183 ?x234))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x209 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x272 (> ?x209 ?x68)))
(let (($x146 (or $x272)))
(and $x146))))))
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
 (let ((?x290 (+ (* 1.0 eps) 0.0)))
 (let (($x292 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x290) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x290))))
 (let (($x43 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x290) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x290))))
 (and $x43 $x292)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x251 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x253 (* (/ 1.0 2.0) ?x31)))
 (let ((?x256 (+ (/ 36056.0 3125.0) ?x253)))
 (or (and (< ?x251 ?x256) (< ?x256 (+ ?x91 (/ 1.0 2.0)))) (= ?x256 ?x251))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x358 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x326 (* (/ 1.0 4.0) ?x33)))
 (let ((?x357 (+ (/ 39051.0 3125.0) ?x326)))
 (or (and (< ?x358 ?x357) (< ?x357 (+ ?x126 (/ 1.0 2.0)))) (= ?x357 ?x358))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x117 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x253 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x253)))
 (or (and (< ?x117 ?x73) (< ?x73 (+ ?x160 (/ 1.0 2.0)))) (= ?x73 ?x117))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x234 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x326 (* (/ 1.0 4.0) ?x33)))
 (let ((?x183 (+ 0.0 ?x326)))
 (or (and (< ?x234 ?x183) (< ?x183 (+ ?x187 (/ 1.0 2.0)))) (= ?x183 ?x234))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x209 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x46 (> (- ?x209) ?x68)))
(let (($x307 (or $x46)))
(and $x307))))))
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
 (let ((?x290 (+ (* 1.0 eps) 0.0)))
 (let (($x292 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x290) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x290))))
 (let (($x43 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x290) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x290))))
 (and $x43 $x292)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x251 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x253 (* (/ 1.0 2.0) ?x31)))
 (let ((?x256 (+ (/ 36056.0 3125.0) ?x253)))
 (or (and (< ?x251 ?x256) (< ?x256 (+ ?x91 (/ 1.0 2.0)))) (= ?x256 ?x251))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x358 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x326 (* (/ 1.0 4.0) ?x33)))
 (let ((?x357 (+ (/ 39051.0 3125.0) ?x326)))
 (or (and (< ?x358 ?x357) (< ?x357 (+ ?x126 (/ 1.0 2.0)))) (= ?x357 ?x358))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x117 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x253 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x253)))
 (or (and (< ?x117 ?x73) (< ?x73 (+ ?x160 (/ 1.0 2.0)))) (= ?x73 ?x117))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x234 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x326 (* (/ 1.0 4.0) ?x33)))
 (let ((?x183 (+ 0.0 ?x326)))
 (or (and (< ?x234 ?x183) (< ?x183 (+ ?x187 (/ 1.0 2.0)))) (= ?x183 ?x234))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x317 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x177 (> ?x317 ?x68)))
(let (($x189 (or $x177)))
(and $x189))))))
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
 (let ((?x290 (+ (* 1.0 eps) 0.0)))
 (let (($x292 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x290) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x290))))
 (let (($x43 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x290) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x290))))
 (and $x43 $x292)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x251 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x253 (* (/ 1.0 2.0) ?x31)))
 (let ((?x256 (+ (/ 36056.0 3125.0) ?x253)))
 (or (and (< ?x251 ?x256) (< ?x256 (+ ?x91 (/ 1.0 2.0)))) (= ?x256 ?x251))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x358 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x326 (* (/ 1.0 4.0) ?x33)))
 (let ((?x357 (+ (/ 39051.0 3125.0) ?x326)))
 (or (and (< ?x358 ?x357) (< ?x357 (+ ?x126 (/ 1.0 2.0)))) (= ?x357 ?x358))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x117 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x253 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x253)))
 (or (and (< ?x117 ?x73) (< ?x73 (+ ?x160 (/ 1.0 2.0)))) (= ?x73 ?x117))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x234 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x326 (* (/ 1.0 4.0) ?x33)))
 (let ((?x183 (+ 0.0 ?x326)))
 (or (and (< ?x234 ?x183) (< ?x183 (+ ?x187 (/ 1.0 2.0)))) (= ?x183 ?x234))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x317 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x125 (> (- ?x317) ?x68)))
(let (($x25 (or $x125)))
(and $x25))))))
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
 (let ((?x367 (+ (* 1.0 eps) 0.0)))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x367) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x367))))
 (let (($x252 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x367) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x367))))
 (and $x252 $x226)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x387 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x10 (* (/ 1.0 2.0) ?x31)))
 (let ((?x352 (+ (/ 72112.0 3125.0) ?x10)))
 (or (and (< ?x387 ?x352) (< ?x352 (+ ?x91 (/ 1.0 2.0)))) (= ?x352 ?x387))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x383 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x337 (+ (/ 78102.0 3125.0) ?x191)))
 (or (and (< ?x383 ?x337) (< ?x337 (+ ?x126 (/ 1.0 2.0)))) (= ?x337 ?x383))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x373 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x10 (* (/ 1.0 2.0) ?x31)))
 (let ((?x376 (+ 0.0 ?x10)))
 (or (and (< ?x373 ?x376) (< ?x376 (+ ?x160 (/ 1.0 2.0)))) (= ?x376 ?x373))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x200 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x199 (+ 0.0 ?x191)))
 (or (and (< ?x200 ?x199) (< ?x199 (+ ?x187 (/ 1.0 2.0)))) (= ?x199 ?x200))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x343 (* (/ 1.0 2.0) xi0)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x11 (+ ?x344 (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x317 (* 1.0 (- ?x155 ?x11))))
(let (($x388 (> ?x317 ?x68)))
(let (($x391 (or $x388)))
(and $x391)))))))))))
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
 (let ((?x367 (+ (* 1.0 eps) 0.0)))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x367) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x367))))
 (let (($x252 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x367) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x367))))
 (and $x252 $x226)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x387 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x10 (* (/ 1.0 2.0) ?x31)))
 (let ((?x352 (+ (/ 72112.0 3125.0) ?x10)))
 (or (and (< ?x387 ?x352) (< ?x352 (+ ?x91 (/ 1.0 2.0)))) (= ?x352 ?x387))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x383 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x337 (+ (/ 78102.0 3125.0) ?x191)))
 (or (and (< ?x383 ?x337) (< ?x337 (+ ?x126 (/ 1.0 2.0)))) (= ?x337 ?x383))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x373 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x10 (* (/ 1.0 2.0) ?x31)))
 (let ((?x376 (+ 0.0 ?x10)))
 (or (and (< ?x373 ?x376) (< ?x376 (+ ?x160 (/ 1.0 2.0)))) (= ?x376 ?x373))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x200 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x199 (+ 0.0 ?x191)))
 (or (and (< ?x200 ?x199) (< ?x199 (+ ?x187 (/ 1.0 2.0)))) (= ?x199 ?x200))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x343 (* (/ 1.0 2.0) xi0)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x11 (+ ?x344 (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x317 (* 1.0 (- ?x155 ?x11))))
(let (($x25 (> (- ?x317) ?x68)))
(let (($x141 (or $x25)))
(and $x141)))))))))))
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
 (let ((?x367 (+ (* 1.0 eps) 0.0)))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x367) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x367))))
 (let (($x252 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x367) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x367))))
 (and $x252 $x226)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x387 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x10 (* (/ 1.0 2.0) ?x31)))
 (let ((?x352 (+ (/ 72112.0 3125.0) ?x10)))
 (or (and (< ?x387 ?x352) (< ?x352 (+ ?x91 (/ 1.0 2.0)))) (= ?x352 ?x387))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x383 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x337 (+ (/ 78102.0 3125.0) ?x191)))
 (or (and (< ?x383 ?x337) (< ?x337 (+ ?x126 (/ 1.0 2.0)))) (= ?x337 ?x383))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x373 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x10 (* (/ 1.0 2.0) ?x31)))
 (let ((?x376 (+ 0.0 ?x10)))
 (or (and (< ?x373 ?x376) (< ?x376 (+ ?x160 (/ 1.0 2.0)))) (= ?x376 ?x373))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x200 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x199 (+ 0.0 ?x191)))
 (or (and (< ?x200 ?x199) (< ?x199 (+ ?x187 (/ 1.0 2.0)))) (= ?x199 ?x200))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x347 (* (/ 1.0 4.0) xi1)))
(let ((?x348 (+ 0.0 ?x347)))
(let ((?x217 (+ ?x348 (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x386 (* 1.0 (- ?x156 ?x217))))
(let (($x316 (> ?x386 ?x68)))
(let (($x148 (or $x316)))
(and $x148)))))))))))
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
 (let ((?x367 (+ (* 1.0 eps) 0.0)))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x367) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x367))))
 (let (($x252 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x367) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x367))))
 (and $x252 $x226)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x387 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x10 (* (/ 1.0 2.0) ?x31)))
 (let ((?x352 (+ (/ 72112.0 3125.0) ?x10)))
 (or (and (< ?x387 ?x352) (< ?x352 (+ ?x91 (/ 1.0 2.0)))) (= ?x352 ?x387))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x383 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x337 (+ (/ 78102.0 3125.0) ?x191)))
 (or (and (< ?x383 ?x337) (< ?x337 (+ ?x126 (/ 1.0 2.0)))) (= ?x337 ?x383))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x373 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x10 (* (/ 1.0 2.0) ?x31)))
 (let ((?x376 (+ 0.0 ?x10)))
 (or (and (< ?x373 ?x376) (< ?x376 (+ ?x160 (/ 1.0 2.0)))) (= ?x376 ?x373))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x200 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x199 (+ 0.0 ?x191)))
 (or (and (< ?x200 ?x199) (< ?x199 (+ ?x187 (/ 1.0 2.0)))) (= ?x199 ?x200))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x347 (* (/ 1.0 4.0) xi1)))
(let ((?x348 (+ 0.0 ?x347)))
(let ((?x217 (+ ?x348 (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x386 (* 1.0 (- ?x156 ?x217))))
(let (($x389 (> (- ?x386) ?x68)))
(let (($x139 (or $x389)))
(and $x139)))))))))))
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
 (let ((?x367 (+ (* 1.0 eps) 0.0)))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x367) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x367))))
 (let (($x252 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x367) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x367))))
 (and $x252 $x226)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x387 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x10 (* (/ 1.0 2.0) ?x31)))
 (let ((?x352 (+ (/ 72112.0 3125.0) ?x10)))
 (or (and (< ?x387 ?x352) (< ?x352 (+ ?x91 (/ 1.0 2.0)))) (= ?x352 ?x387))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x383 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x337 (+ (/ 78102.0 3125.0) ?x191)))
 (or (and (< ?x383 ?x337) (< ?x337 (+ ?x126 (/ 1.0 2.0)))) (= ?x337 ?x383))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x373 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x10 (* (/ 1.0 2.0) ?x31)))
 (let ((?x376 (+ 0.0 ?x10)))
 (or (and (< ?x373 ?x376) (< ?x376 (+ ?x160 (/ 1.0 2.0)))) (= ?x376 ?x373))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x200 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x199 (+ 0.0 ?x191)))
 (or (and (< ?x200 ?x199) (< ?x199 (+ ?x187 (/ 1.0 2.0)))) (= ?x199 ?x200))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x148 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x106 (> ?x148 ?x68)))
(let (($x112 (or $x106)))
(and $x112))))))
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
 (let ((?x367 (+ (* 1.0 eps) 0.0)))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x367) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x367))))
 (let (($x252 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x367) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x367))))
 (and $x252 $x226)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x387 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x10 (* (/ 1.0 2.0) ?x31)))
 (let ((?x352 (+ (/ 72112.0 3125.0) ?x10)))
 (or (and (< ?x387 ?x352) (< ?x352 (+ ?x91 (/ 1.0 2.0)))) (= ?x352 ?x387))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x383 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x337 (+ (/ 78102.0 3125.0) ?x191)))
 (or (and (< ?x383 ?x337) (< ?x337 (+ ?x126 (/ 1.0 2.0)))) (= ?x337 ?x383))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x373 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x10 (* (/ 1.0 2.0) ?x31)))
 (let ((?x376 (+ 0.0 ?x10)))
 (or (and (< ?x373 ?x376) (< ?x376 (+ ?x160 (/ 1.0 2.0)))) (= ?x376 ?x373))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x200 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x199 (+ 0.0 ?x191)))
 (or (and (< ?x200 ?x199) (< ?x199 (+ ?x187 (/ 1.0 2.0)))) (= ?x199 ?x200))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x148 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x241 (> (- ?x148) ?x68)))
(let (($x43 (or $x241)))
(and $x43))))))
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
 (let ((?x367 (+ (* 1.0 eps) 0.0)))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x367) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x367))))
 (let (($x252 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x367) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x367))))
 (and $x252 $x226)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x387 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x10 (* (/ 1.0 2.0) ?x31)))
 (let ((?x352 (+ (/ 72112.0 3125.0) ?x10)))
 (or (and (< ?x387 ?x352) (< ?x352 (+ ?x91 (/ 1.0 2.0)))) (= ?x352 ?x387))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x383 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x337 (+ (/ 78102.0 3125.0) ?x191)))
 (or (and (< ?x383 ?x337) (< ?x337 (+ ?x126 (/ 1.0 2.0)))) (= ?x337 ?x383))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x373 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x10 (* (/ 1.0 2.0) ?x31)))
 (let ((?x376 (+ 0.0 ?x10)))
 (or (and (< ?x373 ?x376) (< ?x376 (+ ?x160 (/ 1.0 2.0)))) (= ?x376 ?x373))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x200 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x199 (+ 0.0 ?x191)))
 (or (and (< ?x200 ?x199) (< ?x199 (+ ?x187 (/ 1.0 2.0)))) (= ?x199 ?x200))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x118 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x23 (> ?x118 ?x68)))
(let (($x268 (or $x23)))
(and $x268))))))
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
 (let ((?x367 (+ (* 1.0 eps) 0.0)))
 (let (($x226 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x367) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x367))))
 (let (($x252 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x367) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x367))))
 (and $x252 $x226)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x387 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x10 (* (/ 1.0 2.0) ?x31)))
 (let ((?x352 (+ (/ 72112.0 3125.0) ?x10)))
 (or (and (< ?x387 ?x352) (< ?x352 (+ ?x91 (/ 1.0 2.0)))) (= ?x352 ?x387))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x383 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x337 (+ (/ 78102.0 3125.0) ?x191)))
 (or (and (< ?x383 ?x337) (< ?x337 (+ ?x126 (/ 1.0 2.0)))) (= ?x337 ?x383))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x373 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x10 (* (/ 1.0 2.0) ?x31)))
 (let ((?x376 (+ 0.0 ?x10)))
 (or (and (< ?x373 ?x376) (< ?x376 (+ ?x160 (/ 1.0 2.0)))) (= ?x376 ?x373))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x200 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x199 (+ 0.0 ?x191)))
 (or (and (< ?x200 ?x199) (< ?x199 (+ ?x187 (/ 1.0 2.0)))) (= ?x199 ?x200))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x118 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x293 (> (- ?x118) ?x68)))
(let (($x301 (or $x293)))
(and $x301))))))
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
 (let ((?x193 (+ (* 1.0 eps) 0.0)))
 (let (($x75 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x193) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x193))))
 (let (($x240 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x193) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x193))))
 (and $x240 $x75)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x249 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x267 (+ (/ 36056.0 3125.0) ?x246)))
 (or (and (< ?x249 ?x267) (< ?x267 (+ ?x91 (/ 1.0 2.0)))) (= ?x267 ?x249))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x190 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x271 (* (/ 1.0 4.0) ?x33)))
 (let ((?x81 (+ (/ 39051.0 3125.0) ?x271)))
 (or (and (< ?x190 ?x81) (< ?x81 (+ ?x126 (/ 1.0 2.0)))) (= ?x81 ?x190))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x39 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x267 (+ (/ 36056.0 3125.0) ?x246)))
 (or (and (< ?x39 ?x267) (< ?x267 (+ ?x160 (/ 1.0 2.0)))) (= ?x267 ?x39))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x243 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x271 (* (/ 1.0 4.0) ?x33)))
 (let ((?x81 (+ (/ 39051.0 3125.0) ?x271)))
 (or (and (< ?x243 ?x81) (< ?x81 (+ ?x187 (/ 1.0 2.0)))) (= ?x81 ?x243))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x331 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x118 (* 1.0 (- ?x155 ?x331))))
(let (($x299 (> ?x118 ?x68)))
(let (($x291 (or $x299)))
(and $x291)))))))))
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
 (let ((?x193 (+ (* 1.0 eps) 0.0)))
 (let (($x75 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x193) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x193))))
 (let (($x240 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x193) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x193))))
 (and $x240 $x75)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x249 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x267 (+ (/ 36056.0 3125.0) ?x246)))
 (or (and (< ?x249 ?x267) (< ?x267 (+ ?x91 (/ 1.0 2.0)))) (= ?x267 ?x249))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x190 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x271 (* (/ 1.0 4.0) ?x33)))
 (let ((?x81 (+ (/ 39051.0 3125.0) ?x271)))
 (or (and (< ?x190 ?x81) (< ?x81 (+ ?x126 (/ 1.0 2.0)))) (= ?x81 ?x190))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x39 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x267 (+ (/ 36056.0 3125.0) ?x246)))
 (or (and (< ?x39 ?x267) (< ?x267 (+ ?x160 (/ 1.0 2.0)))) (= ?x267 ?x39))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x243 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x271 (* (/ 1.0 4.0) ?x33)))
 (let ((?x81 (+ (/ 39051.0 3125.0) ?x271)))
 (or (and (< ?x243 ?x81) (< ?x81 (+ ?x187 (/ 1.0 2.0)))) (= ?x81 ?x243))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x331 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x118 (* 1.0 (- ?x155 ?x331))))
(let (($x301 (> (- ?x118) ?x68)))
(let (($x359 (or $x301)))
(and $x359)))))))))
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
 (let ((?x193 (+ (* 1.0 eps) 0.0)))
 (let (($x75 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x193) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x193))))
 (let (($x240 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x193) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x193))))
 (and $x240 $x75)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x249 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x267 (+ (/ 36056.0 3125.0) ?x246)))
 (or (and (< ?x249 ?x267) (< ?x267 (+ ?x91 (/ 1.0 2.0)))) (= ?x267 ?x249))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x190 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x271 (* (/ 1.0 4.0) ?x33)))
 (let ((?x81 (+ (/ 39051.0 3125.0) ?x271)))
 (or (and (< ?x190 ?x81) (< ?x81 (+ ?x126 (/ 1.0 2.0)))) (= ?x81 ?x190))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x39 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x267 (+ (/ 36056.0 3125.0) ?x246)))
 (or (and (< ?x39 ?x267) (< ?x267 (+ ?x160 (/ 1.0 2.0)))) (= ?x267 ?x39))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x243 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x271 (* (/ 1.0 4.0) ?x33)))
 (let ((?x81 (+ (/ 39051.0 3125.0) ?x271)))
 (or (and (< ?x243 ?x81) (< ?x81 (+ ?x187 (/ 1.0 2.0)))) (= ?x81 ?x243))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x333 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x326 (* 1.0 (- ?x156 ?x333))))
(let (($x277 (> ?x326 ?x68)))
(let (($x314 (or $x277)))
(and $x314)))))))))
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
 (let ((?x193 (+ (* 1.0 eps) 0.0)))
 (let (($x75 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x193) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x193))))
 (let (($x240 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x193) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x193))))
 (and $x240 $x75)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x249 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x267 (+ (/ 36056.0 3125.0) ?x246)))
 (or (and (< ?x249 ?x267) (< ?x267 (+ ?x91 (/ 1.0 2.0)))) (= ?x267 ?x249))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x190 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x271 (* (/ 1.0 4.0) ?x33)))
 (let ((?x81 (+ (/ 39051.0 3125.0) ?x271)))
 (or (and (< ?x190 ?x81) (< ?x81 (+ ?x126 (/ 1.0 2.0)))) (= ?x81 ?x190))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x39 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x267 (+ (/ 36056.0 3125.0) ?x246)))
 (or (and (< ?x39 ?x267) (< ?x267 (+ ?x160 (/ 1.0 2.0)))) (= ?x267 ?x39))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x243 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x271 (* (/ 1.0 4.0) ?x33)))
 (let ((?x81 (+ (/ 39051.0 3125.0) ?x271)))
 (or (and (< ?x243 ?x81) (< ?x81 (+ ?x187 (/ 1.0 2.0)))) (= ?x81 ?x243))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x333 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x326 (* 1.0 (- ?x156 ?x333))))
(let (($x150 (> (- ?x326) ?x68)))
(let (($x224 (or $x150)))
(and $x224)))))))))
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
 (let ((?x193 (+ (* 1.0 eps) 0.0)))
 (let (($x75 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x193) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x193))))
 (let (($x240 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x193) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x193))))
 (and $x240 $x75)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x249 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x267 (+ (/ 36056.0 3125.0) ?x246)))
 (or (and (< ?x249 ?x267) (< ?x267 (+ ?x91 (/ 1.0 2.0)))) (= ?x267 ?x249))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x190 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x271 (* (/ 1.0 4.0) ?x33)))
 (let ((?x81 (+ (/ 39051.0 3125.0) ?x271)))
 (or (and (< ?x190 ?x81) (< ?x81 (+ ?x126 (/ 1.0 2.0)))) (= ?x81 ?x190))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x39 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x267 (+ (/ 36056.0 3125.0) ?x246)))
 (or (and (< ?x39 ?x267) (< ?x267 (+ ?x160 (/ 1.0 2.0)))) (= ?x267 ?x39))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x243 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x271 (* (/ 1.0 4.0) ?x33)))
 (let ((?x81 (+ (/ 39051.0 3125.0) ?x271)))
 (or (and (< ?x243 ?x81) (< ?x81 (+ ?x187 (/ 1.0 2.0)))) (= ?x81 ?x243))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x331 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x160 (to_real s_e1_k0)))
(let ((?x214 (* (/ 1.0 100.0) ?x160)))
(let ((?x314 (* 1.0 (- ?x214 ?x331))))
(let (($x289 (> ?x314 ?x68)))
(let (($x369 (or $x289)))
(and $x369)))))))))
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
 (let ((?x193 (+ (* 1.0 eps) 0.0)))
 (let (($x75 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x193) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x193))))
 (let (($x240 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x193) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x193))))
 (and $x240 $x75)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x249 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x267 (+ (/ 36056.0 3125.0) ?x246)))
 (or (and (< ?x249 ?x267) (< ?x267 (+ ?x91 (/ 1.0 2.0)))) (= ?x267 ?x249))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x190 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x271 (* (/ 1.0 4.0) ?x33)))
 (let ((?x81 (+ (/ 39051.0 3125.0) ?x271)))
 (or (and (< ?x190 ?x81) (< ?x81 (+ ?x126 (/ 1.0 2.0)))) (= ?x81 ?x190))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x39 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x267 (+ (/ 36056.0 3125.0) ?x246)))
 (or (and (< ?x39 ?x267) (< ?x267 (+ ?x160 (/ 1.0 2.0)))) (= ?x267 ?x39))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x243 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x271 (* (/ 1.0 4.0) ?x33)))
 (let ((?x81 (+ (/ 39051.0 3125.0) ?x271)))
 (or (and (< ?x243 ?x81) (< ?x81 (+ ?x187 (/ 1.0 2.0)))) (= ?x81 ?x243))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x331 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x160 (to_real s_e1_k0)))
(let ((?x214 (* (/ 1.0 100.0) ?x160)))
(let ((?x314 (* 1.0 (- ?x214 ?x331))))
(let (($x140 (> (- ?x314) ?x68)))
(let (($x358 (or $x140)))
(and $x358)))))))))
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
 (let ((?x193 (+ (* 1.0 eps) 0.0)))
 (let (($x75 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x193) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x193))))
 (let (($x240 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x193) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x193))))
 (and $x240 $x75)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x249 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x267 (+ (/ 36056.0 3125.0) ?x246)))
 (or (and (< ?x249 ?x267) (< ?x267 (+ ?x91 (/ 1.0 2.0)))) (= ?x267 ?x249))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x190 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x271 (* (/ 1.0 4.0) ?x33)))
 (let ((?x81 (+ (/ 39051.0 3125.0) ?x271)))
 (or (and (< ?x190 ?x81) (< ?x81 (+ ?x126 (/ 1.0 2.0)))) (= ?x81 ?x190))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x39 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x267 (+ (/ 36056.0 3125.0) ?x246)))
 (or (and (< ?x39 ?x267) (< ?x267 (+ ?x160 (/ 1.0 2.0)))) (= ?x267 ?x39))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x243 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x271 (* (/ 1.0 4.0) ?x33)))
 (let ((?x81 (+ (/ 39051.0 3125.0) ?x271)))
 (or (and (< ?x243 ?x81) (< ?x81 (+ ?x187 (/ 1.0 2.0)))) (= ?x81 ?x243))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x333 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x187 (to_real s_e1_k1)))
(let ((?x215 (* (/ 1.0 100.0) ?x187)))
(let ((?x237 (* 1.0 (- ?x215 ?x333))))
(let (($x381 (> ?x237 ?x68)))
(let (($x239 (or $x381)))
(and $x239)))))))))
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
 (let ((?x193 (+ (* 1.0 eps) 0.0)))
 (let (($x75 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x193) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x193))))
 (let (($x240 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x193) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x193))))
 (and $x240 $x75)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x249 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x267 (+ (/ 36056.0 3125.0) ?x246)))
 (or (and (< ?x249 ?x267) (< ?x267 (+ ?x91 (/ 1.0 2.0)))) (= ?x267 ?x249))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x190 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x271 (* (/ 1.0 4.0) ?x33)))
 (let ((?x81 (+ (/ 39051.0 3125.0) ?x271)))
 (or (and (< ?x190 ?x81) (< ?x81 (+ ?x126 (/ 1.0 2.0)))) (= ?x81 ?x190))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x39 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x267 (+ (/ 36056.0 3125.0) ?x246)))
 (or (and (< ?x39 ?x267) (< ?x267 (+ ?x160 (/ 1.0 2.0)))) (= ?x267 ?x39))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x243 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x271 (* (/ 1.0 4.0) ?x33)))
 (let ((?x81 (+ (/ 39051.0 3125.0) ?x271)))
 (or (and (< ?x243 ?x81) (< ?x81 (+ ?x187 (/ 1.0 2.0)))) (= ?x81 ?x243))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x333 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x187 (to_real s_e1_k1)))
(let ((?x215 (* (/ 1.0 100.0) ?x187)))
(let ((?x237 (* 1.0 (- ?x215 ?x333))))
(let (($x72 (> (- ?x237) ?x68)))
(let (($x122 (or $x72)))
(and $x122)))))))))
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
 (let ((?x175 (+ (* 1.0 eps) 0.0)))
 (let (($x302 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x175) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x175))))
 (let (($x41 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x175) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x175))))
 (and $x41 $x302)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x20 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x21 (* (/ 1.0 2.0) ?x31)))
 (let ((?x14 (+ (/ 72112.0 3125.0) ?x21)))
 (or (and (< ?x20 ?x14) (< ?x14 (+ ?x91 (/ 1.0 2.0)))) (= ?x14 ?x20))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x321 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x177 (* (/ 1.0 4.0) ?x33)))
 (let ((?x8 (+ (/ 78102.0 3125.0) ?x177)))
 (or (and (< ?x321 ?x8) (< ?x8 (+ ?x126 (/ 1.0 2.0)))) (= ?x8 ?x321))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x307 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x21 (* (/ 1.0 2.0) ?x31)))
 (let ((?x14 (+ (/ 72112.0 3125.0) ?x21)))
 (or (and (< ?x307 ?x14) (< ?x14 (+ ?x160 (/ 1.0 2.0)))) (= ?x14 ?x307))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x106 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x177 (* (/ 1.0 4.0) ?x33)))
 (let ((?x8 (+ (/ 78102.0 3125.0) ?x177)))
 (or (and (< ?x106 ?x8) (< ?x8 (+ ?x187 (/ 1.0 2.0)))) (= ?x8 ?x106))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x316 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x331 (* 1.0 (- ?x155 ?x316))))
(let (($x332 (> ?x331 ?x68)))
(let (($x76 (or $x332)))
(and $x76)))))))))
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
 (let ((?x175 (+ (* 1.0 eps) 0.0)))
 (let (($x302 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x175) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x175))))
 (let (($x41 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x175) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x175))))
 (and $x41 $x302)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x20 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x21 (* (/ 1.0 2.0) ?x31)))
 (let ((?x14 (+ (/ 72112.0 3125.0) ?x21)))
 (or (and (< ?x20 ?x14) (< ?x14 (+ ?x91 (/ 1.0 2.0)))) (= ?x14 ?x20))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x321 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x177 (* (/ 1.0 4.0) ?x33)))
 (let ((?x8 (+ (/ 78102.0 3125.0) ?x177)))
 (or (and (< ?x321 ?x8) (< ?x8 (+ ?x126 (/ 1.0 2.0)))) (= ?x8 ?x321))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x307 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x21 (* (/ 1.0 2.0) ?x31)))
 (let ((?x14 (+ (/ 72112.0 3125.0) ?x21)))
 (or (and (< ?x307 ?x14) (< ?x14 (+ ?x160 (/ 1.0 2.0)))) (= ?x14 ?x307))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x106 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x177 (* (/ 1.0 4.0) ?x33)))
 (let ((?x8 (+ (/ 78102.0 3125.0) ?x177)))
 (or (and (< ?x106 ?x8) (< ?x8 (+ ?x187 (/ 1.0 2.0)))) (= ?x8 ?x106))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x316 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x331 (* 1.0 (- ?x155 ?x316))))
(let (($x323 (> (- ?x331) ?x68)))
(let (($x75 (or $x323)))
(and $x75)))))))))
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
 (let ((?x175 (+ (* 1.0 eps) 0.0)))
 (let (($x302 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x175) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x175))))
 (let (($x41 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x175) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x175))))
 (and $x41 $x302)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x20 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x21 (* (/ 1.0 2.0) ?x31)))
 (let ((?x14 (+ (/ 72112.0 3125.0) ?x21)))
 (or (and (< ?x20 ?x14) (< ?x14 (+ ?x91 (/ 1.0 2.0)))) (= ?x14 ?x20))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x321 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x177 (* (/ 1.0 4.0) ?x33)))
 (let ((?x8 (+ (/ 78102.0 3125.0) ?x177)))
 (or (and (< ?x321 ?x8) (< ?x8 (+ ?x126 (/ 1.0 2.0)))) (= ?x8 ?x321))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x307 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x21 (* (/ 1.0 2.0) ?x31)))
 (let ((?x14 (+ (/ 72112.0 3125.0) ?x21)))
 (or (and (< ?x307 ?x14) (< ?x14 (+ ?x160 (/ 1.0 2.0)))) (= ?x14 ?x307))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x106 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x177 (* (/ 1.0 4.0) ?x33)))
 (let ((?x8 (+ (/ 78102.0 3125.0) ?x177)))
 (or (and (< ?x106 ?x8) (< ?x8 (+ ?x187 (/ 1.0 2.0)))) (= ?x8 ?x106))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x389 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x391 (* 1.0 (- ?x156 ?x389))))
(let (($x72 (> ?x391 ?x68)))
(let (($x274 (or $x72)))
(and $x274)))))))))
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
 (let ((?x175 (+ (* 1.0 eps) 0.0)))
 (let (($x302 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x175) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x175))))
 (let (($x41 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x175) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x175))))
 (and $x41 $x302)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x20 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x21 (* (/ 1.0 2.0) ?x31)))
 (let ((?x14 (+ (/ 72112.0 3125.0) ?x21)))
 (or (and (< ?x20 ?x14) (< ?x14 (+ ?x91 (/ 1.0 2.0)))) (= ?x14 ?x20))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x321 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x177 (* (/ 1.0 4.0) ?x33)))
 (let ((?x8 (+ (/ 78102.0 3125.0) ?x177)))
 (or (and (< ?x321 ?x8) (< ?x8 (+ ?x126 (/ 1.0 2.0)))) (= ?x8 ?x321))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x307 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x21 (* (/ 1.0 2.0) ?x31)))
 (let ((?x14 (+ (/ 72112.0 3125.0) ?x21)))
 (or (and (< ?x307 ?x14) (< ?x14 (+ ?x160 (/ 1.0 2.0)))) (= ?x14 ?x307))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x106 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x177 (* (/ 1.0 4.0) ?x33)))
 (let ((?x8 (+ (/ 78102.0 3125.0) ?x177)))
 (or (and (< ?x106 ?x8) (< ?x8 (+ ?x187 (/ 1.0 2.0)))) (= ?x8 ?x106))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x389 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x391 (* 1.0 (- ?x156 ?x389))))
(let (($x387 (> (- ?x391) ?x68)))
(let (($x64 (or $x387)))
(and $x64)))))))))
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
 (let ((?x175 (+ (* 1.0 eps) 0.0)))
 (let (($x302 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x175) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x175))))
 (let (($x41 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x175) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x175))))
 (and $x41 $x302)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x20 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x21 (* (/ 1.0 2.0) ?x31)))
 (let ((?x14 (+ (/ 72112.0 3125.0) ?x21)))
 (or (and (< ?x20 ?x14) (< ?x14 (+ ?x91 (/ 1.0 2.0)))) (= ?x14 ?x20))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x321 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x177 (* (/ 1.0 4.0) ?x33)))
 (let ((?x8 (+ (/ 78102.0 3125.0) ?x177)))
 (or (and (< ?x321 ?x8) (< ?x8 (+ ?x126 (/ 1.0 2.0)))) (= ?x8 ?x321))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x307 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x21 (* (/ 1.0 2.0) ?x31)))
 (let ((?x14 (+ (/ 72112.0 3125.0) ?x21)))
 (or (and (< ?x307 ?x14) (< ?x14 (+ ?x160 (/ 1.0 2.0)))) (= ?x14 ?x307))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x106 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x177 (* (/ 1.0 4.0) ?x33)))
 (let ((?x8 (+ (/ 78102.0 3125.0) ?x177)))
 (or (and (< ?x106 ?x8) (< ?x8 (+ ?x187 (/ 1.0 2.0)))) (= ?x8 ?x106))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x316 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x160 (to_real s_e1_k0)))
(let ((?x214 (* (/ 1.0 100.0) ?x160)))
(let ((?x274 (* 1.0 (- ?x214 ?x316))))
(let (($x62 (> ?x274 ?x68)))
(let (($x15 (or $x62)))
(and $x15)))))))))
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
 (let ((?x175 (+ (* 1.0 eps) 0.0)))
 (let (($x302 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x175) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x175))))
 (let (($x41 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x175) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x175))))
 (and $x41 $x302)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x20 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x21 (* (/ 1.0 2.0) ?x31)))
 (let ((?x14 (+ (/ 72112.0 3125.0) ?x21)))
 (or (and (< ?x20 ?x14) (< ?x14 (+ ?x91 (/ 1.0 2.0)))) (= ?x14 ?x20))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x321 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x177 (* (/ 1.0 4.0) ?x33)))
 (let ((?x8 (+ (/ 78102.0 3125.0) ?x177)))
 (or (and (< ?x321 ?x8) (< ?x8 (+ ?x126 (/ 1.0 2.0)))) (= ?x8 ?x321))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x307 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x21 (* (/ 1.0 2.0) ?x31)))
 (let ((?x14 (+ (/ 72112.0 3125.0) ?x21)))
 (or (and (< ?x307 ?x14) (< ?x14 (+ ?x160 (/ 1.0 2.0)))) (= ?x14 ?x307))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x106 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x177 (* (/ 1.0 4.0) ?x33)))
 (let ((?x8 (+ (/ 78102.0 3125.0) ?x177)))
 (or (and (< ?x106 ?x8) (< ?x8 (+ ?x187 (/ 1.0 2.0)))) (= ?x8 ?x106))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x316 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x160 (to_real s_e1_k0)))
(let ((?x214 (* (/ 1.0 100.0) ?x160)))
(let ((?x274 (* 1.0 (- ?x214 ?x316))))
(let (($x115 (> (- ?x274) ?x68)))
(let (($x278 (or $x115)))
(and $x278)))))))))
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
 (let ((?x175 (+ (* 1.0 eps) 0.0)))
 (let (($x302 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x175) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x175))))
 (let (($x41 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x175) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x175))))
 (and $x41 $x302)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x20 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x21 (* (/ 1.0 2.0) ?x31)))
 (let ((?x14 (+ (/ 72112.0 3125.0) ?x21)))
 (or (and (< ?x20 ?x14) (< ?x14 (+ ?x91 (/ 1.0 2.0)))) (= ?x14 ?x20))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x321 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x177 (* (/ 1.0 4.0) ?x33)))
 (let ((?x8 (+ (/ 78102.0 3125.0) ?x177)))
 (or (and (< ?x321 ?x8) (< ?x8 (+ ?x126 (/ 1.0 2.0)))) (= ?x8 ?x321))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x307 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x21 (* (/ 1.0 2.0) ?x31)))
 (let ((?x14 (+ (/ 72112.0 3125.0) ?x21)))
 (or (and (< ?x307 ?x14) (< ?x14 (+ ?x160 (/ 1.0 2.0)))) (= ?x14 ?x307))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x106 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x177 (* (/ 1.0 4.0) ?x33)))
 (let ((?x8 (+ (/ 78102.0 3125.0) ?x177)))
 (or (and (< ?x106 ?x8) (< ?x8 (+ ?x187 (/ 1.0 2.0)))) (= ?x8 ?x106))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x389 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x187 (to_real s_e1_k1)))
(let ((?x215 (* (/ 1.0 100.0) ?x187)))
(let ((?x356 (* 1.0 (- ?x215 ?x389))))
(let (($x139 (> ?x356 ?x68)))
(let (($x76 (or $x139)))
(and $x76)))))))))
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
 (let ((?x175 (+ (* 1.0 eps) 0.0)))
 (let (($x302 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x175) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x175))))
 (let (($x41 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x175) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x175))))
 (and $x41 $x302)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x20 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x21 (* (/ 1.0 2.0) ?x31)))
 (let ((?x14 (+ (/ 72112.0 3125.0) ?x21)))
 (or (and (< ?x20 ?x14) (< ?x14 (+ ?x91 (/ 1.0 2.0)))) (= ?x14 ?x20))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x321 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x177 (* (/ 1.0 4.0) ?x33)))
 (let ((?x8 (+ (/ 78102.0 3125.0) ?x177)))
 (or (and (< ?x321 ?x8) (< ?x8 (+ ?x126 (/ 1.0 2.0)))) (= ?x8 ?x321))))))))
(assert
 (let ((?x160 (to_real s_e1_k0)))
 (let ((?x307 (- ?x160 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x21 (* (/ 1.0 2.0) ?x31)))
 (let ((?x14 (+ (/ 72112.0 3125.0) ?x21)))
 (or (and (< ?x307 ?x14) (< ?x14 (+ ?x160 (/ 1.0 2.0)))) (= ?x14 ?x307))))))))
(assert
 (let ((?x187 (to_real s_e1_k1)))
 (let ((?x106 (- ?x187 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x177 (* (/ 1.0 4.0) ?x33)))
 (let ((?x8 (+ (/ 78102.0 3125.0) ?x177)))
 (or (and (< ?x106 ?x8) (< ?x8 (+ ?x187 (/ 1.0 2.0)))) (= ?x8 ?x106))))))))
(assert
 (let (($x216 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x216))))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x389 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x187 (to_real s_e1_k1)))
(let ((?x215 (* (/ 1.0 100.0) ?x187)))
(let ((?x356 (* 1.0 (- ?x215 ?x389))))
(let (($x251 (> (- ?x356) ?x68)))
(let (($x151 (or $x251)))
(and $x151)))))))))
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
 (let ((?x16 (+ (* 1.0 eps) 0.0)))
 (let (($x324 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x16) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x16))))
 (let (($x132 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x16) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x16))))
 (and $x132 $x324)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x50 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x234 (* (/ 1.0 2.0) ?x31)))
 (let ((?x84 (+ (/ 36056.0 3125.0) ?x234)))
 (or (and (< ?x50 ?x84) (< ?x84 (+ ?x91 (/ 1.0 2.0)))) (= ?x84 ?x50))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x288 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x11 (* (/ 1.0 4.0) ?x33)))
 (let ((?x147 (+ (/ 39051.0 3125.0) ?x11)))
 (or (and (< ?x288 ?x147) (< ?x147 (+ ?x126 (/ 1.0 2.0)))) (= ?x147 ?x288))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x241 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x184 (* 1.0 (- ?x155 ?x241))))
(let (($x185 (> ?x184 ?x68)))
(let (($x214 (or $x185)))
(and $x214)))))))))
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
 (let ((?x16 (+ (* 1.0 eps) 0.0)))
 (let (($x324 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x16) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x16))))
 (let (($x132 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x16) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x16))))
 (and $x132 $x324)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x50 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x234 (* (/ 1.0 2.0) ?x31)))
 (let ((?x84 (+ (/ 36056.0 3125.0) ?x234)))
 (or (and (< ?x50 ?x84) (< ?x84 (+ ?x91 (/ 1.0 2.0)))) (= ?x84 ?x50))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x288 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x11 (* (/ 1.0 4.0) ?x33)))
 (let ((?x147 (+ (/ 39051.0 3125.0) ?x11)))
 (or (and (< ?x288 ?x147) (< ?x147 (+ ?x126 (/ 1.0 2.0)))) (= ?x147 ?x288))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x241 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x184 (* 1.0 (- ?x155 ?x241))))
(let (($x159 (> (- ?x184) ?x68)))
(let (($x265 (or $x159)))
(and $x265)))))))))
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
 (let ((?x16 (+ (* 1.0 eps) 0.0)))
 (let (($x324 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x16) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x16))))
 (let (($x132 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x16) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x16))))
 (and $x132 $x324)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x50 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x234 (* (/ 1.0 2.0) ?x31)))
 (let ((?x84 (+ (/ 36056.0 3125.0) ?x234)))
 (or (and (< ?x50 ?x84) (< ?x84 (+ ?x91 (/ 1.0 2.0)))) (= ?x84 ?x50))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x288 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x11 (* (/ 1.0 4.0) ?x33)))
 (let ((?x147 (+ (/ 39051.0 3125.0) ?x11)))
 (or (and (< ?x288 ?x147) (< ?x147 (+ ?x126 (/ 1.0 2.0)))) (= ?x147 ?x288))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x166 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x212 (* 1.0 (- ?x156 ?x166))))
(let (($x213 (> ?x212 ?x68)))
(let (($x191 (or $x213)))
(and $x191)))))))))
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
 (let ((?x16 (+ (* 1.0 eps) 0.0)))
 (let (($x324 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x16) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x16))))
 (let (($x132 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x16) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x16))))
 (and $x132 $x324)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x50 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x234 (* (/ 1.0 2.0) ?x31)))
 (let ((?x84 (+ (/ 36056.0 3125.0) ?x234)))
 (or (and (< ?x50 ?x84) (< ?x84 (+ ?x91 (/ 1.0 2.0)))) (= ?x84 ?x50))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x288 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x11 (* (/ 1.0 4.0) ?x33)))
 (let ((?x147 (+ (/ 39051.0 3125.0) ?x11)))
 (or (and (< ?x288 ?x147) (< ?x147 (+ ?x126 (/ 1.0 2.0)))) (= ?x147 ?x288))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x166 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x212 (* 1.0 (- ?x156 ?x166))))
(let (($x160 (> (- ?x212) ?x68)))
(let (($x51 (or $x160)))
(and $x51)))))))))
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
 (let ((?x244 (+ (* 1.0 eps) 0.0)))
 (let (($x96 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x244) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x244))))
 (let (($x24 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x244) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x244))))
 (and $x24 $x96)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x26 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x334 (* (/ 1.0 2.0) ?x31)))
 (let ((?x273 (+ (/ 72112.0 3125.0) ?x334)))
 (or (and (< ?x26 ?x273) (< ?x273 (+ ?x91 (/ 1.0 2.0)))) (= ?x273 ?x26))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x151 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x57 (* (/ 1.0 4.0) ?x33)))
 (let ((?x316 (+ (/ 78102.0 3125.0) ?x57)))
 (or (and (< ?x151 ?x316) (< ?x316 (+ ?x126 (/ 1.0 2.0)))) (= ?x316 ?x151))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x294 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x241 (* 1.0 (- ?x155 ?x294))))
(let (($x23 (> ?x241 ?x68)))
(let (($x28 (or $x23)))
(and $x28)))))))))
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
 (let ((?x244 (+ (* 1.0 eps) 0.0)))
 (let (($x96 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x244) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x244))))
 (let (($x24 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x244) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x244))))
 (and $x24 $x96)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x26 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x334 (* (/ 1.0 2.0) ?x31)))
 (let ((?x273 (+ (/ 72112.0 3125.0) ?x334)))
 (or (and (< ?x26 ?x273) (< ?x273 (+ ?x91 (/ 1.0 2.0)))) (= ?x273 ?x26))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x151 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x57 (* (/ 1.0 4.0) ?x33)))
 (let ((?x316 (+ (/ 78102.0 3125.0) ?x57)))
 (or (and (< ?x151 ?x316) (< ?x316 (+ ?x126 (/ 1.0 2.0)))) (= ?x316 ?x151))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x294 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x241 (* 1.0 (- ?x155 ?x294))))
(let (($x211 (> (- ?x241) ?x68)))
(let (($x214 (or $x211)))
(and $x214)))))))))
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
 (let ((?x244 (+ (* 1.0 eps) 0.0)))
 (let (($x96 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x244) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x244))))
 (let (($x24 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x244) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x244))))
 (and $x24 $x96)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x26 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x334 (* (/ 1.0 2.0) ?x31)))
 (let ((?x273 (+ (/ 72112.0 3125.0) ?x334)))
 (or (and (< ?x26 ?x273) (< ?x273 (+ ?x91 (/ 1.0 2.0)))) (= ?x273 ?x26))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x151 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x57 (* (/ 1.0 4.0) ?x33)))
 (let ((?x316 (+ (/ 78102.0 3125.0) ?x57)))
 (or (and (< ?x151 ?x316) (< ?x316 (+ ?x126 (/ 1.0 2.0)))) (= ?x316 ?x151))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x149 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x216 (* 1.0 (- ?x156 ?x149))))
(let (($x160 (> ?x216 ?x68)))
(let (($x128 (or $x160)))
(and $x128)))))))))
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
 (let ((?x244 (+ (* 1.0 eps) 0.0)))
 (let (($x96 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x244) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x244))))
 (let (($x24 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x244) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x244))))
 (and $x24 $x96)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x26 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x334 (* (/ 1.0 2.0) ?x31)))
 (let ((?x273 (+ (/ 72112.0 3125.0) ?x334)))
 (or (and (< ?x26 ?x273) (< ?x273 (+ ?x91 (/ 1.0 2.0)))) (= ?x273 ?x26))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x151 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x57 (* (/ 1.0 4.0) ?x33)))
 (let ((?x316 (+ (/ 78102.0 3125.0) ?x57)))
 (or (and (< ?x151 ?x316) (< ?x316 (+ ?x126 (/ 1.0 2.0)))) (= ?x316 ?x151))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x68 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x149 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x216 (* 1.0 (- ?x156 ?x149))))
(let (($x389 (> (- ?x216) ?x68)))
(let (($x267 (or $x389)))
(and $x267)))))))))
(check-sat)

