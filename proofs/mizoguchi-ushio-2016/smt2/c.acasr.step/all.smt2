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
(let (($x196 (or $x69)))
(and $x196)))))))))))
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
(let (($x196 (or $x66)))
(and $x196)))))))))))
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
(let (($x196 (or $x77)))
(and $x196)))))))))))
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
(let ((?x194 (* 1.0 (- ?x214 ?x346))))
(let (($x255 (> ?x194 ?x68)))
(let (($x342 (or $x255)))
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
(let ((?x194 (* 1.0 (- ?x214 ?x346))))
(let (($x266 (> (- ?x194) ?x68)))
(let (($x342 (or $x266)))
(and $x342)))))))))))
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
(let (($x342 (or $x259)))
(and $x342)))))))))))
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
(let (($x287 (> (- ?x339) ?x68)))
(let (($x342 (or $x287)))
(and $x342)))))))))))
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
(let ((?x169 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x67 (> ?x169 ?x68)))
(let (($x196 (or $x67)))
(and $x196))))))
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
(let ((?x169 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x70 (> (- ?x169) ?x68)))
(let (($x196 (or $x70)))
(and $x196))))))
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
(let ((?x264 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x237 (> ?x264 ?x68)))
(let (($x196 (or $x237)))
(and $x196))))))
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
(let ((?x264 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x176 (> (- ?x264) ?x68)))
(let (($x196 (or $x176)))
(and $x196))))))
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
(let ((?x194 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x178 (> ?x194 ?x68)))
(let (($x342 (or $x178)))
(and $x342))))))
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
(let ((?x194 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x236 (> (- ?x194) ?x68)))
(let (($x342 (or $x236)))
(and $x342))))))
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
(let ((?x144 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x230 (> ?x144 ?x68)))
(let (($x342 (or $x230)))
(and $x342))))))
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
(let ((?x144 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x258 (> (- ?x144) ?x68)))
(let (($x342 (or $x258)))
(and $x342))))))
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
(let (($x69 (or $x290)))
(and $x69)))))))))))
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
(let (($x69 (or $x323)))
(and $x69)))))))))))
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
(let (($x69 (or $x325)))
(and $x69)))))))))))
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
(let ((?x70 (* 1.0 (- ?x214 ?x346))))
(let (($x255 (> ?x70 ?x98)))
(let (($x342 (or $x255)))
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
(let ((?x70 (* 1.0 (- ?x214 ?x346))))
(let (($x287 (> (- ?x70) ?x98)))
(let (($x342 (or $x287)))
(and $x342)))))))))))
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
(let ((?x227 (* 1.0 (- ?x215 ?x350))))
(let (($x137 (> ?x227 ?x98)))
(let (($x342 (or $x137)))
(and $x342)))))))))))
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
(let ((?x227 (* 1.0 (- ?x215 ?x350))))
(let (($x171 (> (- ?x227) ?x98)))
(let (($x342 (or $x171)))
(and $x342)))))))))))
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
(let ((?x110 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x177 (> ?x110 ?x98)))
(let (($x69 (or $x177)))
(and $x69))))))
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
(let ((?x110 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x170 (> (- ?x110) ?x98)))
(let (($x69 (or $x170)))
(and $x69))))))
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
(let ((?x178 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x194 (> ?x178 ?x98)))
(let (($x69 (or $x194)))
(and $x69))))))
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
(let ((?x178 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x257 (> (- ?x178) ?x98)))
(let (($x69 (or $x257)))
(and $x69))))))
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
(let ((?x70 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x205 (> ?x70 ?x98)))
(let (($x342 (or $x205)))
(and $x342))))))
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
(let ((?x70 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x204 (> (- ?x70) ?x98)))
(let (($x342 (or $x204)))
(and $x342))))))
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
(let ((?x236 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x237 (> ?x236 ?x98)))
(let (($x342 (or $x237)))
(and $x342))))))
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
(let ((?x236 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e3_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x176 (> (- ?x236) ?x98)))
(let (($x342 (or $x176)))
(and $x342))))))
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
(let (($x70 (or $x103)))
(and $x70)))))))))))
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
(let (($x70 (or $x136)))
(and $x70)))))))))))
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
(let (($x70 (or $x69)))
(and $x70)))))))))))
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
(let ((?x65 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x200 (> ?x65 ?x79)))
(let (($x80 (or $x200)))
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
(let ((?x65 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x233 (> (- ?x65) ?x79)))
(let (($x80 (or $x233)))
(and $x80))))))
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
(let ((?x206 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x178 (> ?x206 ?x79)))
(let (($x80 (or $x178)))
(and $x80))))))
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
(let ((?x206 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x111 (> (- ?x206) ?x79)))
(let (($x80 (or $x111)))
(and $x80))))))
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
(let (($x67 (or $x198)))
(and $x67)))))))))))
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
(let (($x67 (or $x70)))
(and $x67)))))))))))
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
(let (($x67 (or $x66)))
(and $x67)))))))))))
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
(let ((?x205 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x137 (> ?x205 ?x79)))
(let (($x80 (or $x137)))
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
(let ((?x205 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x233 (> (- ?x205) ?x79)))
(let (($x80 (or $x233)))
(and $x80))))))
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
(let ((?x133 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x135 (> ?x133 ?x79)))
(let (($x80 (or $x135)))
(and $x80))))))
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
(let ((?x133 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x232 (> (- ?x133) ?x79)))
(let (($x80 (or $x232)))
(and $x80))))))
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
(let (($x103 (or $x196)))
(and $x103)))))))))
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
(let (($x103 (or $x177)))
(and $x103)))))))))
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
(let (($x103 (or $x102)))
(and $x103)))))))))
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
(let ((?x104 (* 1.0 (- ?x214 ?x224))))
(let (($x137 (> ?x104 ?x78)))
(let (($x79 (or $x137)))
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
(let ((?x104 (* 1.0 (- ?x214 ?x224))))
(let (($x219 (> (- ?x104) ?x78)))
(let (($x79 (or $x219)))
(and $x79)))))))))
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
(let ((?x203 (* 1.0 (- ?x215 ?x228))))
(let (($x69 (> ?x203 ?x78)))
(let (($x79 (or $x69)))
(and $x79)))))))))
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
(let ((?x203 (* 1.0 (- ?x215 ?x228))))
(let (($x234 (> (- ?x203) ?x78)))
(let (($x79 (or $x234)))
(and $x79)))))))))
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
(let (($x198 (or $x80)))
(and $x198)))))))))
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
(let (($x198 (or $x104)))
(and $x198)))))))))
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
(let (($x198 (or $x197)))
(and $x198)))))))))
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
(let ((?x74 (* 1.0 (- ?x214 ?x224))))
(let (($x218 (> ?x74 ?x68)))
(let (($x81 (or $x218)))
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
(let ((?x74 (* 1.0 (- ?x214 ?x224))))
(let (($x194 (> (- ?x74) ?x68)))
(let (($x81 (or $x194)))
(and $x81)))))))))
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
(let ((?x178 (* 1.0 (- ?x215 ?x228))))
(let (($x177 (> ?x178 ?x68)))
(let (($x81 (or $x177)))
(and $x81)))))))))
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
(let ((?x178 (* 1.0 (- ?x215 ?x228))))
(let (($x234 (> (- ?x178) ?x68)))
(let (($x81 (or $x234)))
(and $x81)))))))))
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
(let (($x144 (or $x137)))
(and $x144)))))))))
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
(let (($x144 (or $x74)))
(and $x144)))))))))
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
(let (($x144 (or $x143)))
(and $x144)))))))))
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
(let (($x78 (or $x77)))
(and $x78)))))))))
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
(let (($x78 (or $x102)))
(and $x78)))))))))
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
(let (($x78 (or $x100)))
(and $x78)))))))))
(check-sat)

