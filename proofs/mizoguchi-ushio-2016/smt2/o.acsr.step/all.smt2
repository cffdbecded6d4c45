; relcheck query o.acsr.step:00:u0:blocked
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x223 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x223 ?x221) (< ?x221 (+ ?x222 (/ 1.0 2.0)))) (= ?x221 ?x223))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x251 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x251 ?x249) (< ?x249 (+ ?x250 (/ 1.0 2.0)))) (= ?x249 ?x251))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x283 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x283 ?x221) (< ?x221 (+ ?x282 (/ 1.0 2.0)))) (= ?x221 ?x283))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x310 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x310 ?x249) (< ?x249 (+ ?x309 (/ 1.0 2.0)))) (= ?x249 ?x310))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
(let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
(let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
(let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x61 (and $x159 $x218 $x279 $x338)))
(let (($x233 (not $x61)))
(and $x233))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e0:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x223 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x223 ?x221) (< ?x221 (+ ?x222 (/ 1.0 2.0)))) (= ?x221 ?x223))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x251 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x251 ?x249) (< ?x249 (+ ?x250 (/ 1.0 2.0)))) (= ?x249 ?x251))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x283 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x283 ?x221) (< ?x221 (+ ?x282 (/ 1.0 2.0)))) (= ?x221 ?x283))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x310 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x310 ?x249) (< ?x249 (+ ?x309 (/ 1.0 2.0)))) (= ?x249 ?x310))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x339 (* (/ 1.0 2.0) xi0)))
(let ((?x340 (+ 0.0 ?x339)))
(let ((?x342 (+ ?x340 (/ 9014.0 78125.0))))
(let ((?x229 (* 1.0 (- ?x342 ?x157))))
(let (($x240 (> ?x229 ?x232)))
(let (($x320 (or $x240)))
(and $x320)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e0:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x223 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x223 ?x221) (< ?x221 (+ ?x222 (/ 1.0 2.0)))) (= ?x221 ?x223))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x251 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x251 ?x249) (< ?x249 (+ ?x250 (/ 1.0 2.0)))) (= ?x249 ?x251))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x283 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x283 ?x221) (< ?x221 (+ ?x282 (/ 1.0 2.0)))) (= ?x221 ?x283))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x310 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x310 ?x249) (< ?x249 (+ ?x309 (/ 1.0 2.0)))) (= ?x249 ?x310))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x339 (* (/ 1.0 2.0) xi0)))
(let ((?x340 (+ 0.0 ?x339)))
(let ((?x342 (+ ?x340 (/ 9014.0 78125.0))))
(let ((?x229 (* 1.0 (- ?x342 ?x157))))
(let (($x266 (> (- ?x229) ?x232)))
(let (($x298 (or $x266)))
(and $x298)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e0:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x223 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x223 ?x221) (< ?x221 (+ ?x222 (/ 1.0 2.0)))) (= ?x221 ?x223))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x251 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x251 ?x249) (< ?x249 (+ ?x250 (/ 1.0 2.0)))) (= ?x249 ?x251))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x283 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x283 ?x221) (< ?x221 (+ ?x282 (/ 1.0 2.0)))) (= ?x221 ?x283))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x310 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x310 ?x249) (< ?x249 (+ ?x309 (/ 1.0 2.0)))) (= ?x249 ?x310))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x343 (* (/ 1.0 4.0) xi1)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x346 (+ ?x344 (/ 39051.0 312500.0))))
(let ((?x268 (* 1.0 (- ?x346 ?x158))))
(let (($x291 (> ?x268 ?x232)))
(let (($x180 (or $x291)))
(and $x180)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e0:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x223 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x223 ?x221) (< ?x221 (+ ?x222 (/ 1.0 2.0)))) (= ?x221 ?x223))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x251 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x251 ?x249) (< ?x249 (+ ?x250 (/ 1.0 2.0)))) (= ?x249 ?x251))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x283 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x283 ?x221) (< ?x221 (+ ?x282 (/ 1.0 2.0)))) (= ?x221 ?x283))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x310 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x310 ?x249) (< ?x249 (+ ?x309 (/ 1.0 2.0)))) (= ?x249 ?x310))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x343 (* (/ 1.0 4.0) xi1)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x346 (+ ?x344 (/ 39051.0 312500.0))))
(let ((?x268 (* 1.0 (- ?x346 ?x158))))
(let (($x319 (> (- ?x268) ?x232)))
(let (($x316 (or $x319)))
(and $x316)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e1:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x223 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x223 ?x221) (< ?x221 (+ ?x222 (/ 1.0 2.0)))) (= ?x221 ?x223))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x251 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x251 ?x249) (< ?x249 (+ ?x250 (/ 1.0 2.0)))) (= ?x249 ?x251))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x283 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x283 ?x221) (< ?x221 (+ ?x282 (/ 1.0 2.0)))) (= ?x221 ?x283))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x310 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x310 ?x249) (< ?x249 (+ ?x309 (/ 1.0 2.0)))) (= ?x249 ?x310))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x162 (to_real s0_e1_k0)))
(let ((?x216 (* (/ 1.0 10.0) ?x162)))
(let ((?x339 (* (/ 1.0 2.0) xi0)))
(let ((?x340 (+ 0.0 ?x339)))
(let ((?x342 (+ ?x340 (/ 9014.0 78125.0))))
(let ((?x233 (* 1.0 (- ?x342 ?x216))))
(let (($x180 (> ?x233 ?x232)))
(let (($x238 (or $x180)))
(and $x238)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e1:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x223 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x223 ?x221) (< ?x221 (+ ?x222 (/ 1.0 2.0)))) (= ?x221 ?x223))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x251 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x251 ?x249) (< ?x249 (+ ?x250 (/ 1.0 2.0)))) (= ?x249 ?x251))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x283 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x283 ?x221) (< ?x221 (+ ?x282 (/ 1.0 2.0)))) (= ?x221 ?x283))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x310 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x310 ?x249) (< ?x249 (+ ?x309 (/ 1.0 2.0)))) (= ?x249 ?x310))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x162 (to_real s0_e1_k0)))
(let ((?x216 (* (/ 1.0 10.0) ?x162)))
(let ((?x339 (* (/ 1.0 2.0) xi0)))
(let ((?x340 (+ 0.0 ?x339)))
(let ((?x342 (+ ?x340 (/ 9014.0 78125.0))))
(let ((?x233 (* 1.0 (- ?x342 ?x216))))
(let (($x196 (> (- ?x233) ?x232)))
(let (($x326 (or $x196)))
(and $x326)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e1:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x223 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x223 ?x221) (< ?x221 (+ ?x222 (/ 1.0 2.0)))) (= ?x221 ?x223))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x251 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x251 ?x249) (< ?x249 (+ ?x250 (/ 1.0 2.0)))) (= ?x249 ?x251))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x283 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x283 ?x221) (< ?x221 (+ ?x282 (/ 1.0 2.0)))) (= ?x221 ?x283))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x310 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x310 ?x249) (< ?x249 (+ ?x309 (/ 1.0 2.0)))) (= ?x249 ?x310))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x189 (to_real s0_e1_k1)))
(let ((?x217 (* (/ 1.0 10.0) ?x189)))
(let ((?x343 (* (/ 1.0 4.0) xi1)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x346 (+ ?x344 (/ 39051.0 312500.0))))
(let ((?x75 (* 1.0 (- ?x346 ?x217))))
(let (($x74 (> ?x75 ?x232)))
(let (($x147 (or $x74)))
(and $x147)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e1:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x223 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x223 ?x221) (< ?x221 (+ ?x222 (/ 1.0 2.0)))) (= ?x221 ?x223))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x251 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x251 ?x249) (< ?x249 (+ ?x250 (/ 1.0 2.0)))) (= ?x249 ?x251))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x283 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x283 ?x221) (< ?x221 (+ ?x282 (/ 1.0 2.0)))) (= ?x221 ?x283))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x310 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x310 ?x249) (< ?x249 (+ ?x309 (/ 1.0 2.0)))) (= ?x249 ?x310))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x189 (to_real s0_e1_k1)))
(let ((?x217 (* (/ 1.0 10.0) ?x189)))
(let ((?x343 (* (/ 1.0 4.0) xi1)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x346 (+ ?x344 (/ 39051.0 312500.0))))
(let ((?x75 (* 1.0 (- ?x346 ?x217))))
(let (($x83 (> (- ?x75) ?x232)))
(let (($x300 (or $x83)))
(and $x300)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e2:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x223 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x223 ?x221) (< ?x221 (+ ?x222 (/ 1.0 2.0)))) (= ?x221 ?x223))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x251 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x251 ?x249) (< ?x249 (+ ?x250 (/ 1.0 2.0)))) (= ?x249 ?x251))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x283 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x283 ?x221) (< ?x221 (+ ?x282 (/ 1.0 2.0)))) (= ?x221 ?x283))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x310 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x310 ?x249) (< ?x249 (+ ?x309 (/ 1.0 2.0)))) (= ?x249 ?x310))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x316 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e2_k0))))))
(let (($x147 (> ?x316 ?x232)))
(let (($x146 (or $x147)))
(and $x146))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e2:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x223 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x223 ?x221) (< ?x221 (+ ?x222 (/ 1.0 2.0)))) (= ?x221 ?x223))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x251 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x251 ?x249) (< ?x249 (+ ?x250 (/ 1.0 2.0)))) (= ?x249 ?x251))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x283 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x283 ?x221) (< ?x221 (+ ?x282 (/ 1.0 2.0)))) (= ?x221 ?x283))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x310 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x310 ?x249) (< ?x249 (+ ?x309 (/ 1.0 2.0)))) (= ?x249 ?x310))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x316 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e2_k0))))))
(let (($x206 (> (- ?x316) ?x232)))
(let (($x320 (or $x206)))
(and $x320))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e2:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x223 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x223 ?x221) (< ?x221 (+ ?x222 (/ 1.0 2.0)))) (= ?x221 ?x223))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x251 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x251 ?x249) (< ?x249 (+ ?x250 (/ 1.0 2.0)))) (= ?x249 ?x251))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x283 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x283 ?x221) (< ?x221 (+ ?x282 (/ 1.0 2.0)))) (= ?x221 ?x283))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x310 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x310 ?x249) (< ?x249 (+ ?x309 (/ 1.0 2.0)))) (= ?x249 ?x310))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x70 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e2_k1))))))
(let (($x69 (> ?x70 ?x232)))
(let (($x352 (or $x69)))
(and $x352))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e2:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x223 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x223 ?x221) (< ?x221 (+ ?x222 (/ 1.0 2.0)))) (= ?x221 ?x223))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x251 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x251 ?x249) (< ?x249 (+ ?x250 (/ 1.0 2.0)))) (= ?x249 ?x251))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x283 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x283 ?x221) (< ?x221 (+ ?x282 (/ 1.0 2.0)))) (= ?x221 ?x283))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x310 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x310 ?x249) (< ?x249 (+ ?x309 (/ 1.0 2.0)))) (= ?x249 ?x310))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x70 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e2_k1))))))
(let (($x289 (> (- ?x70) ?x232)))
(let (($x199 (or $x289)))
(and $x199))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e3:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x223 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x223 ?x221) (< ?x221 (+ ?x222 (/ 1.0 2.0)))) (= ?x221 ?x223))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x251 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x251 ?x249) (< ?x249 (+ ?x250 (/ 1.0 2.0)))) (= ?x249 ?x251))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x283 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x283 ?x221) (< ?x221 (+ ?x282 (/ 1.0 2.0)))) (= ?x221 ?x283))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x310 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x310 ?x249) (< ?x249 (+ ?x309 (/ 1.0 2.0)))) (= ?x249 ?x310))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x300 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e3_k0))))))
(let (($x352 (> ?x300 ?x232)))
(let (($x320 (or $x352)))
(and $x320))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e3:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x223 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x223 ?x221) (< ?x221 (+ ?x222 (/ 1.0 2.0)))) (= ?x221 ?x223))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x251 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x251 ?x249) (< ?x249 (+ ?x250 (/ 1.0 2.0)))) (= ?x249 ?x251))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x283 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x283 ?x221) (< ?x221 (+ ?x282 (/ 1.0 2.0)))) (= ?x221 ?x283))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x310 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x310 ?x249) (< ?x249 (+ ?x309 (/ 1.0 2.0)))) (= ?x249 ?x310))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x300 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e3_k0))))))
(let (($x298 (> (- ?x300) ?x232)))
(let (($x356 (or $x298)))
(and $x356))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e3:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x223 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x223 ?x221) (< ?x221 (+ ?x222 (/ 1.0 2.0)))) (= ?x221 ?x223))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x251 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x251 ?x249) (< ?x249 (+ ?x250 (/ 1.0 2.0)))) (= ?x249 ?x251))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x283 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x283 ?x221) (< ?x221 (+ ?x282 (/ 1.0 2.0)))) (= ?x221 ?x283))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x310 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x310 ?x249) (< ?x249 (+ ?x309 (/ 1.0 2.0)))) (= ?x249 ?x310))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x261 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e3_k1))))))
(let (($x178 (> ?x261 ?x232)))
(let (($x362 (or $x178)))
(and $x362))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e3:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x223 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x223 ?x221) (< ?x221 (+ ?x222 (/ 1.0 2.0)))) (= ?x221 ?x223))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x251 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x251 ?x249) (< ?x249 (+ ?x250 (/ 1.0 2.0)))) (= ?x249 ?x251))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x283 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x221 (+ 0.0 ?x91)))
 (or (and (< ?x283 ?x221) (< ?x221 (+ ?x282 (/ 1.0 2.0)))) (= ?x221 ?x283))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x310 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x249 (+ 0.0 ?x126)))
 (or (and (< ?x310 ?x249) (< ?x249 (+ ?x309 (/ 1.0 2.0)))) (= ?x249 ?x310))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x261 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e3_k1))))))
(let (($x68 (> (- ?x261) ?x232)))
(let (($x146 (or $x68)))
(and $x146))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:blocked
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x255 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x255) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x255))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x255) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x255))))
 (and $x230 $x191)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x50 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x50 ?x49) (< ?x49 (+ ?x93 (/ 1.0 2.0)))) (= ?x49 ?x50))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x151 ?x301) (< ?x301 (+ ?x128 (/ 1.0 2.0)))) (= ?x301 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x141 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x141 ?x49) (< ?x49 (+ ?x162 (/ 1.0 2.0)))) (= ?x49 ?x141))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x150 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x150 ?x301) (< ?x301 (+ ?x189 (/ 1.0 2.0)))) (= ?x301 ?x150))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x67 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x67 ?x73) (< ?x73 (+ ?x222 (/ 1.0 2.0)))) (= ?x73 ?x67))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x59 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x59 ?x63) (< ?x63 (+ ?x250 (/ 1.0 2.0)))) (= ?x63 ?x59))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x102 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x102 ?x73) (< ?x73 (+ ?x282 (/ 1.0 2.0)))) (= ?x73 ?x102))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x373 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x373 ?x63) (< ?x63 (+ ?x309 (/ 1.0 2.0)))) (= ?x63 ?x373))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
(let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
(let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
(let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x61 (and $x159 $x218 $x279 $x338)))
(let (($x163 (not $x61)))
(and $x163))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e0:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x255 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x255) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x255))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x255) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x255))))
 (and $x230 $x191)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x50 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x50 ?x49) (< ?x49 (+ ?x93 (/ 1.0 2.0)))) (= ?x49 ?x50))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x151 ?x301) (< ?x301 (+ ?x128 (/ 1.0 2.0)))) (= ?x301 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x141 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x141 ?x49) (< ?x49 (+ ?x162 (/ 1.0 2.0)))) (= ?x49 ?x141))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x150 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x150 ?x301) (< ?x301 (+ ?x189 (/ 1.0 2.0)))) (= ?x301 ?x150))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x67 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x67 ?x73) (< ?x73 (+ ?x222 (/ 1.0 2.0)))) (= ?x73 ?x67))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x59 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x59 ?x63) (< ?x63 (+ ?x250 (/ 1.0 2.0)))) (= ?x63 ?x59))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x102 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x102 ?x73) (< ?x73 (+ ?x282 (/ 1.0 2.0)))) (= ?x73 ?x102))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x373 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x373 ?x63) (< ?x63 (+ ?x309 (/ 1.0 2.0)))) (= ?x63 ?x373))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x339 (* (/ 1.0 2.0) xi0)))
(let ((?x340 (+ 0.0 ?x339)))
(let ((?x397 (+ ?x340 (/ 18028.0 78125.0))))
(let ((?x104 (* 1.0 (- ?x397 ?x157))))
(let (($x174 (> ?x104 ?x232)))
(let (($x383 (or $x174)))
(and $x383)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e0:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x255 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x255) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x255))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x255) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x255))))
 (and $x230 $x191)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x50 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x50 ?x49) (< ?x49 (+ ?x93 (/ 1.0 2.0)))) (= ?x49 ?x50))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x151 ?x301) (< ?x301 (+ ?x128 (/ 1.0 2.0)))) (= ?x301 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x141 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x141 ?x49) (< ?x49 (+ ?x162 (/ 1.0 2.0)))) (= ?x49 ?x141))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x150 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x150 ?x301) (< ?x301 (+ ?x189 (/ 1.0 2.0)))) (= ?x301 ?x150))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x67 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x67 ?x73) (< ?x73 (+ ?x222 (/ 1.0 2.0)))) (= ?x73 ?x67))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x59 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x59 ?x63) (< ?x63 (+ ?x250 (/ 1.0 2.0)))) (= ?x63 ?x59))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x102 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x102 ?x73) (< ?x73 (+ ?x282 (/ 1.0 2.0)))) (= ?x73 ?x102))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x373 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x373 ?x63) (< ?x63 (+ ?x309 (/ 1.0 2.0)))) (= ?x63 ?x373))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x339 (* (/ 1.0 2.0) xi0)))
(let ((?x340 (+ 0.0 ?x339)))
(let ((?x397 (+ ?x340 (/ 18028.0 78125.0))))
(let ((?x104 (* 1.0 (- ?x397 ?x157))))
(let (($x200 (> (- ?x104) ?x232)))
(let (($x356 (or $x200)))
(and $x356)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e0:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x255 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x255) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x255))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x255) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x255))))
 (and $x230 $x191)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x50 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x50 ?x49) (< ?x49 (+ ?x93 (/ 1.0 2.0)))) (= ?x49 ?x50))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x151 ?x301) (< ?x301 (+ ?x128 (/ 1.0 2.0)))) (= ?x301 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x141 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x141 ?x49) (< ?x49 (+ ?x162 (/ 1.0 2.0)))) (= ?x49 ?x141))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x150 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x150 ?x301) (< ?x301 (+ ?x189 (/ 1.0 2.0)))) (= ?x301 ?x150))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x67 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x67 ?x73) (< ?x73 (+ ?x222 (/ 1.0 2.0)))) (= ?x73 ?x67))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x59 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x59 ?x63) (< ?x63 (+ ?x250 (/ 1.0 2.0)))) (= ?x63 ?x59))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x102 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x102 ?x73) (< ?x73 (+ ?x282 (/ 1.0 2.0)))) (= ?x73 ?x102))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x373 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x373 ?x63) (< ?x63 (+ ?x309 (/ 1.0 2.0)))) (= ?x63 ?x373))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x343 (* (/ 1.0 4.0) xi1)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x399 (+ ?x344 (/ 39051.0 156250.0))))
(let ((?x328 (* 1.0 (- ?x399 ?x158))))
(let (($x331 (> ?x328 ?x232)))
(let (($x209 (or $x331)))
(and $x209)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e0:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x255 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x255) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x255))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x255) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x255))))
 (and $x230 $x191)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x50 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x50 ?x49) (< ?x49 (+ ?x93 (/ 1.0 2.0)))) (= ?x49 ?x50))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x151 ?x301) (< ?x301 (+ ?x128 (/ 1.0 2.0)))) (= ?x301 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x141 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x141 ?x49) (< ?x49 (+ ?x162 (/ 1.0 2.0)))) (= ?x49 ?x141))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x150 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x150 ?x301) (< ?x301 (+ ?x189 (/ 1.0 2.0)))) (= ?x301 ?x150))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x67 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x67 ?x73) (< ?x73 (+ ?x222 (/ 1.0 2.0)))) (= ?x73 ?x67))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x59 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x59 ?x63) (< ?x63 (+ ?x250 (/ 1.0 2.0)))) (= ?x63 ?x59))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x102 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x102 ?x73) (< ?x73 (+ ?x282 (/ 1.0 2.0)))) (= ?x73 ?x102))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x373 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x373 ?x63) (< ?x63 (+ ?x309 (/ 1.0 2.0)))) (= ?x63 ?x373))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x343 (* (/ 1.0 4.0) xi1)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x399 (+ ?x344 (/ 39051.0 156250.0))))
(let ((?x328 (* 1.0 (- ?x399 ?x158))))
(let (($x382 (> (- ?x328) ?x232)))
(let (($x15 (or $x382)))
(and $x15)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e1:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x255 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x255) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x255))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x255) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x255))))
 (and $x230 $x191)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x50 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x50 ?x49) (< ?x49 (+ ?x93 (/ 1.0 2.0)))) (= ?x49 ?x50))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x151 ?x301) (< ?x301 (+ ?x128 (/ 1.0 2.0)))) (= ?x301 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x141 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x141 ?x49) (< ?x49 (+ ?x162 (/ 1.0 2.0)))) (= ?x49 ?x141))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x150 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x150 ?x301) (< ?x301 (+ ?x189 (/ 1.0 2.0)))) (= ?x301 ?x150))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x67 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x67 ?x73) (< ?x73 (+ ?x222 (/ 1.0 2.0)))) (= ?x73 ?x67))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x59 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x59 ?x63) (< ?x63 (+ ?x250 (/ 1.0 2.0)))) (= ?x63 ?x59))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x102 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x102 ?x73) (< ?x73 (+ ?x282 (/ 1.0 2.0)))) (= ?x73 ?x102))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x373 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x373 ?x63) (< ?x63 (+ ?x309 (/ 1.0 2.0)))) (= ?x63 ?x373))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x162 (to_real s0_e1_k0)))
(let ((?x216 (* (/ 1.0 10.0) ?x162)))
(let ((?x339 (* (/ 1.0 2.0) xi0)))
(let ((?x340 (+ 0.0 ?x339)))
(let ((?x397 (+ ?x340 (/ 18028.0 78125.0))))
(let ((?x68 (* 1.0 (- ?x397 ?x216))))
(let (($x209 (> ?x68 ?x232)))
(let (($x355 (or $x209)))
(and $x355)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e1:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x255 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x255) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x255))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x255) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x255))))
 (and $x230 $x191)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x50 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x50 ?x49) (< ?x49 (+ ?x93 (/ 1.0 2.0)))) (= ?x49 ?x50))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x151 ?x301) (< ?x301 (+ ?x128 (/ 1.0 2.0)))) (= ?x301 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x141 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x141 ?x49) (< ?x49 (+ ?x162 (/ 1.0 2.0)))) (= ?x49 ?x141))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x150 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x150 ?x301) (< ?x301 (+ ?x189 (/ 1.0 2.0)))) (= ?x301 ?x150))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x67 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x67 ?x73) (< ?x73 (+ ?x222 (/ 1.0 2.0)))) (= ?x73 ?x67))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x59 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x59 ?x63) (< ?x63 (+ ?x250 (/ 1.0 2.0)))) (= ?x63 ?x59))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x102 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x102 ?x73) (< ?x73 (+ ?x282 (/ 1.0 2.0)))) (= ?x73 ?x102))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x373 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x373 ?x63) (< ?x63 (+ ?x309 (/ 1.0 2.0)))) (= ?x63 ?x373))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x162 (to_real s0_e1_k0)))
(let ((?x216 (* (/ 1.0 10.0) ?x162)))
(let ((?x339 (* (/ 1.0 2.0) xi0)))
(let ((?x340 (+ 0.0 ?x339)))
(let ((?x397 (+ ?x340 (/ 18028.0 78125.0))))
(let ((?x68 (* 1.0 (- ?x397 ?x216))))
(let (($x79 (> (- ?x68) ?x232)))
(let (($x29 (or $x79)))
(and $x29)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e1:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x255 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x255) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x255))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x255) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x255))))
 (and $x230 $x191)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x50 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x50 ?x49) (< ?x49 (+ ?x93 (/ 1.0 2.0)))) (= ?x49 ?x50))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x151 ?x301) (< ?x301 (+ ?x128 (/ 1.0 2.0)))) (= ?x301 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x141 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x141 ?x49) (< ?x49 (+ ?x162 (/ 1.0 2.0)))) (= ?x49 ?x141))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x150 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x150 ?x301) (< ?x301 (+ ?x189 (/ 1.0 2.0)))) (= ?x301 ?x150))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x67 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x67 ?x73) (< ?x73 (+ ?x222 (/ 1.0 2.0)))) (= ?x73 ?x67))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x59 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x59 ?x63) (< ?x63 (+ ?x250 (/ 1.0 2.0)))) (= ?x63 ?x59))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x102 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x102 ?x73) (< ?x73 (+ ?x282 (/ 1.0 2.0)))) (= ?x73 ?x102))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x373 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x373 ?x63) (< ?x63 (+ ?x309 (/ 1.0 2.0)))) (= ?x63 ?x373))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x189 (to_real s0_e1_k1)))
(let ((?x217 (* (/ 1.0 10.0) ?x189)))
(let ((?x343 (* (/ 1.0 4.0) xi1)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x399 (+ ?x344 (/ 39051.0 156250.0))))
(let ((?x71 (* 1.0 (- ?x399 ?x217))))
(let (($x350 (> ?x71 ?x232)))
(let (($x116 (or $x350)))
(and $x116)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e1:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x255 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x255) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x255))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x255) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x255))))
 (and $x230 $x191)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x50 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x50 ?x49) (< ?x49 (+ ?x93 (/ 1.0 2.0)))) (= ?x49 ?x50))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x151 ?x301) (< ?x301 (+ ?x128 (/ 1.0 2.0)))) (= ?x301 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x141 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x141 ?x49) (< ?x49 (+ ?x162 (/ 1.0 2.0)))) (= ?x49 ?x141))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x150 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x150 ?x301) (< ?x301 (+ ?x189 (/ 1.0 2.0)))) (= ?x301 ?x150))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x67 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x67 ?x73) (< ?x73 (+ ?x222 (/ 1.0 2.0)))) (= ?x73 ?x67))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x59 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x59 ?x63) (< ?x63 (+ ?x250 (/ 1.0 2.0)))) (= ?x63 ?x59))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x102 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x102 ?x73) (< ?x73 (+ ?x282 (/ 1.0 2.0)))) (= ?x73 ?x102))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x373 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x373 ?x63) (< ?x63 (+ ?x309 (/ 1.0 2.0)))) (= ?x63 ?x373))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x189 (to_real s0_e1_k1)))
(let ((?x217 (* (/ 1.0 10.0) ?x189)))
(let ((?x343 (* (/ 1.0 4.0) xi1)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x399 (+ ?x344 (/ 39051.0 156250.0))))
(let ((?x71 (* 1.0 (- ?x399 ?x217))))
(let (($x383 (> (- ?x71) ?x232)))
(let (($x365 (or $x383)))
(and $x365)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e2:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x255 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x255) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x255))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x255) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x255))))
 (and $x230 $x191)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x50 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x50 ?x49) (< ?x49 (+ ?x93 (/ 1.0 2.0)))) (= ?x49 ?x50))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x151 ?x301) (< ?x301 (+ ?x128 (/ 1.0 2.0)))) (= ?x301 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x141 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x141 ?x49) (< ?x49 (+ ?x162 (/ 1.0 2.0)))) (= ?x49 ?x141))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x150 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x150 ?x301) (< ?x301 (+ ?x189 (/ 1.0 2.0)))) (= ?x301 ?x150))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x67 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x67 ?x73) (< ?x73 (+ ?x222 (/ 1.0 2.0)))) (= ?x73 ?x67))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x59 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x59 ?x63) (< ?x63 (+ ?x250 (/ 1.0 2.0)))) (= ?x63 ?x59))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x102 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x102 ?x73) (< ?x73 (+ ?x282 (/ 1.0 2.0)))) (= ?x73 ?x102))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x373 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x373 ?x63) (< ?x63 (+ ?x309 (/ 1.0 2.0)))) (= ?x63 ?x373))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x355 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e2_k0))))))
(let (($x116 (> ?x355 ?x232)))
(let (($x164 (or $x116)))
(and $x164))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e2:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x255 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x255) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x255))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x255) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x255))))
 (and $x230 $x191)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x50 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x50 ?x49) (< ?x49 (+ ?x93 (/ 1.0 2.0)))) (= ?x49 ?x50))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x151 ?x301) (< ?x301 (+ ?x128 (/ 1.0 2.0)))) (= ?x301 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x141 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x141 ?x49) (< ?x49 (+ ?x162 (/ 1.0 2.0)))) (= ?x49 ?x141))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x150 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x150 ?x301) (< ?x301 (+ ?x189 (/ 1.0 2.0)))) (= ?x301 ?x150))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x67 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x67 ?x73) (< ?x73 (+ ?x222 (/ 1.0 2.0)))) (= ?x73 ?x67))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x59 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x59 ?x63) (< ?x63 (+ ?x250 (/ 1.0 2.0)))) (= ?x63 ?x59))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x102 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x102 ?x73) (< ?x73 (+ ?x282 (/ 1.0 2.0)))) (= ?x73 ?x102))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x373 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x373 ?x63) (< ?x63 (+ ?x309 (/ 1.0 2.0)))) (= ?x63 ?x373))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x355 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e2_k0))))))
(let (($x238 (> (- ?x355) ?x232)))
(let (($x99 (or $x238)))
(and $x99))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e2:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x255 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x255) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x255))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x255) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x255))))
 (and $x230 $x191)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x50 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x50 ?x49) (< ?x49 (+ ?x93 (/ 1.0 2.0)))) (= ?x49 ?x50))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x151 ?x301) (< ?x301 (+ ?x128 (/ 1.0 2.0)))) (= ?x301 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x141 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x141 ?x49) (< ?x49 (+ ?x162 (/ 1.0 2.0)))) (= ?x49 ?x141))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x150 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x150 ?x301) (< ?x301 (+ ?x189 (/ 1.0 2.0)))) (= ?x301 ?x150))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x67 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x67 ?x73) (< ?x73 (+ ?x222 (/ 1.0 2.0)))) (= ?x73 ?x67))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x59 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x59 ?x63) (< ?x63 (+ ?x250 (/ 1.0 2.0)))) (= ?x63 ?x59))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x102 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x102 ?x73) (< ?x73 (+ ?x282 (/ 1.0 2.0)))) (= ?x73 ?x102))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x373 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x373 ?x63) (< ?x63 (+ ?x309 (/ 1.0 2.0)))) (= ?x63 ?x373))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x29 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e2_k1))))))
(let (($x28 (> ?x29 ?x232)))
(let (($x176 (or $x28)))
(and $x176))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e2:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x255 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x255) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x255))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x255) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x255))))
 (and $x230 $x191)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x50 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x50 ?x49) (< ?x49 (+ ?x93 (/ 1.0 2.0)))) (= ?x49 ?x50))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x151 ?x301) (< ?x301 (+ ?x128 (/ 1.0 2.0)))) (= ?x301 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x141 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x141 ?x49) (< ?x49 (+ ?x162 (/ 1.0 2.0)))) (= ?x49 ?x141))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x150 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x150 ?x301) (< ?x301 (+ ?x189 (/ 1.0 2.0)))) (= ?x301 ?x150))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x67 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x67 ?x73) (< ?x73 (+ ?x222 (/ 1.0 2.0)))) (= ?x73 ?x67))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x59 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x59 ?x63) (< ?x63 (+ ?x250 (/ 1.0 2.0)))) (= ?x63 ?x59))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x102 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x102 ?x73) (< ?x73 (+ ?x282 (/ 1.0 2.0)))) (= ?x73 ?x102))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x373 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x373 ?x63) (< ?x63 (+ ?x309 (/ 1.0 2.0)))) (= ?x63 ?x373))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x29 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e2_k1))))))
(let (($x27 (> (- ?x29) ?x232)))
(let (($x167 (or $x27)))
(and $x167))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e3:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x255 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x255) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x255))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x255) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x255))))
 (and $x230 $x191)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x50 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x50 ?x49) (< ?x49 (+ ?x93 (/ 1.0 2.0)))) (= ?x49 ?x50))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x151 ?x301) (< ?x301 (+ ?x128 (/ 1.0 2.0)))) (= ?x301 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x141 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x141 ?x49) (< ?x49 (+ ?x162 (/ 1.0 2.0)))) (= ?x49 ?x141))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x150 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x150 ?x301) (< ?x301 (+ ?x189 (/ 1.0 2.0)))) (= ?x301 ?x150))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x67 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x67 ?x73) (< ?x73 (+ ?x222 (/ 1.0 2.0)))) (= ?x73 ?x67))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x59 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x59 ?x63) (< ?x63 (+ ?x250 (/ 1.0 2.0)))) (= ?x63 ?x59))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x102 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x102 ?x73) (< ?x73 (+ ?x282 (/ 1.0 2.0)))) (= ?x73 ?x102))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x373 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x373 ?x63) (< ?x63 (+ ?x309 (/ 1.0 2.0)))) (= ?x63 ?x373))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x365 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e3_k0))))))
(let (($x176 (> ?x365 ?x232)))
(let (($x99 (or $x176)))
(and $x99))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e3:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x255 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x255) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x255))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x255) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x255))))
 (and $x230 $x191)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x50 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x50 ?x49) (< ?x49 (+ ?x93 (/ 1.0 2.0)))) (= ?x49 ?x50))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x151 ?x301) (< ?x301 (+ ?x128 (/ 1.0 2.0)))) (= ?x301 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x141 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x141 ?x49) (< ?x49 (+ ?x162 (/ 1.0 2.0)))) (= ?x49 ?x141))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x150 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x150 ?x301) (< ?x301 (+ ?x189 (/ 1.0 2.0)))) (= ?x301 ?x150))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x67 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x67 ?x73) (< ?x73 (+ ?x222 (/ 1.0 2.0)))) (= ?x73 ?x67))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x59 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x59 ?x63) (< ?x63 (+ ?x250 (/ 1.0 2.0)))) (= ?x63 ?x59))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x102 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x102 ?x73) (< ?x73 (+ ?x282 (/ 1.0 2.0)))) (= ?x73 ?x102))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x373 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x373 ?x63) (< ?x63 (+ ?x309 (/ 1.0 2.0)))) (= ?x63 ?x373))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x365 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e3_k0))))))
(let (($x85 (> (- ?x365) ?x232)))
(let (($x389 (or $x85)))
(and $x389))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e3:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x255 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x255) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x255))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x255) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x255))))
 (and $x230 $x191)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x50 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x50 ?x49) (< ?x49 (+ ?x93 (/ 1.0 2.0)))) (= ?x49 ?x50))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x151 ?x301) (< ?x301 (+ ?x128 (/ 1.0 2.0)))) (= ?x301 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x141 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x141 ?x49) (< ?x49 (+ ?x162 (/ 1.0 2.0)))) (= ?x49 ?x141))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x150 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x150 ?x301) (< ?x301 (+ ?x189 (/ 1.0 2.0)))) (= ?x301 ?x150))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x67 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x67 ?x73) (< ?x73 (+ ?x222 (/ 1.0 2.0)))) (= ?x73 ?x67))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x59 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x59 ?x63) (< ?x63 (+ ?x250 (/ 1.0 2.0)))) (= ?x63 ?x59))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x102 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x102 ?x73) (< ?x73 (+ ?x282 (/ 1.0 2.0)))) (= ?x73 ?x102))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x373 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x373 ?x63) (< ?x63 (+ ?x309 (/ 1.0 2.0)))) (= ?x63 ?x373))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x366 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e3_k1))))))
(let (($x244 (> ?x366 ?x232)))
(let (($x353 (or $x244)))
(and $x353))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e3:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(declare-fun s0_e3_k0 () Int)
(declare-fun s0_e3_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x255 (+ (* 1.0 eps) 0.0)))
 (let (($x191 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x255) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x255))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x255) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x255))))
 (and $x230 $x191)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x50 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x50 ?x49) (< ?x49 (+ ?x93 (/ 1.0 2.0)))) (= ?x49 ?x50))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x151 ?x301) (< ?x301 (+ ?x128 (/ 1.0 2.0)))) (= ?x301 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x141 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x49 (+ (/ 36056.0 15625.0) ?x44)))
 (or (and (< ?x141 ?x49) (< ?x49 (+ ?x162 (/ 1.0 2.0)))) (= ?x49 ?x141))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x150 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x301 (+ (/ 39051.0 15625.0) ?x304)))
 (or (and (< ?x150 ?x301) (< ?x301 (+ ?x189 (/ 1.0 2.0)))) (= ?x301 ?x150))))))))
(assert
 (let ((?x222 (to_real s0_e2_k0)))
 (let ((?x67 (- ?x222 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x67 ?x73) (< ?x73 (+ ?x222 (/ 1.0 2.0)))) (= ?x73 ?x67))))))))
(assert
 (let ((?x250 (to_real s0_e2_k1)))
 (let ((?x59 (- ?x250 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x59 ?x63) (< ?x63 (+ ?x250 (/ 1.0 2.0)))) (= ?x63 ?x59))))))))
(assert
 (let ((?x282 (to_real s0_e3_k0)))
 (let ((?x102 (- ?x282 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x44 (* (/ 1.0 2.0) ?x31)))
 (let ((?x73 (+ 0.0 ?x44)))
 (or (and (< ?x102 ?x73) (< ?x73 (+ ?x282 (/ 1.0 2.0)))) (= ?x73 ?x102))))))))
(assert
 (let ((?x309 (to_real s0_e3_k1)))
 (let ((?x373 (- ?x309 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x304 (* (/ 1.0 4.0) ?x33)))
 (let ((?x63 (+ 0.0 ?x304)))
 (or (and (< ?x373 ?x63) (< ?x63 (+ ?x309 (/ 1.0 2.0)))) (= ?x63 ?x373))))))))
(assert
 (let (($x338 (and (and (>= s0_e3_k0 0) (<= s0_e3_k0 4)) (and (>= s0_e3_k1 0) (<= s0_e3_k1 4)))))
 (let (($x279 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218 $x279 $x338))))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x366 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e3_k1))))))
(let (($x379 (> (- ?x366) ?x232)))
(let (($x164 (or $x379)))
(and $x164))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:blocked
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x62 (+ (* 1.0 eps) 0.0)))
 (let (($x303 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x62) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x62))))
 (let (($x12 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x62) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x62))))
 (and $x12 $x303)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x227 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x226 (+ (/ 18028.0 15625.0) ?x255)))
 (or (and (< ?x227 ?x226) (< ?x226 (+ ?x93 (/ 1.0 2.0)))) (= ?x226 ?x227))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x208 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x368 (+ (/ 39051.0 31250.0) ?x371)))
 (or (and (< ?x208 ?x368) (< ?x368 (+ ?x128 (/ 1.0 2.0)))) (= ?x368 ?x208))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x66 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x177 (+ 0.0 ?x255)))
 (or (and (< ?x66 ?x177) (< ?x177 (+ ?x162 (/ 1.0 2.0)))) (= ?x177 ?x66))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x372 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x370 (+ 0.0 ?x371)))
 (or (and (< ?x372 ?x370) (< ?x370 (+ ?x189 (/ 1.0 2.0)))) (= ?x370 ?x372))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
(let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x222 (and $x159 $x218)))
(let (($x219 (not $x222)))
(and $x219))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:e0:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x62 (+ (* 1.0 eps) 0.0)))
 (let (($x303 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x62) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x62))))
 (let (($x12 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x62) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x62))))
 (and $x12 $x303)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x227 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x226 (+ (/ 18028.0 15625.0) ?x255)))
 (or (and (< ?x227 ?x226) (< ?x226 (+ ?x93 (/ 1.0 2.0)))) (= ?x226 ?x227))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x208 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x368 (+ (/ 39051.0 31250.0) ?x371)))
 (or (and (< ?x208 ?x368) (< ?x368 (+ ?x128 (/ 1.0 2.0)))) (= ?x368 ?x208))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x66 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x177 (+ 0.0 ?x255)))
 (or (and (< ?x66 ?x177) (< ?x177 (+ ?x162 (/ 1.0 2.0)))) (= ?x177 ?x66))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x372 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x370 (+ 0.0 ?x371)))
 (or (and (< ?x372 ?x370) (< ?x370 (+ ?x189 (/ 1.0 2.0)))) (= ?x370 ?x372))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x339 (* (/ 1.0 2.0) xi0)))
(let ((?x340 (+ 0.0 ?x339)))
(let ((?x258 (+ ?x340 (/ 9014.0 78125.0))))
(let ((?x306 (* 1.0 (- ?x258 ?x157))))
(let (($x307 (> ?x306 ?x232)))
(let (($x250 (or $x307)))
(and $x250)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:e0:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x62 (+ (* 1.0 eps) 0.0)))
 (let (($x303 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x62) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x62))))
 (let (($x12 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x62) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x62))))
 (and $x12 $x303)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x227 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x226 (+ (/ 18028.0 15625.0) ?x255)))
 (or (and (< ?x227 ?x226) (< ?x226 (+ ?x93 (/ 1.0 2.0)))) (= ?x226 ?x227))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x208 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x368 (+ (/ 39051.0 31250.0) ?x371)))
 (or (and (< ?x208 ?x368) (< ?x368 (+ ?x128 (/ 1.0 2.0)))) (= ?x368 ?x208))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x66 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x177 (+ 0.0 ?x255)))
 (or (and (< ?x66 ?x177) (< ?x177 (+ ?x162 (/ 1.0 2.0)))) (= ?x177 ?x66))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x372 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x370 (+ 0.0 ?x371)))
 (or (and (< ?x372 ?x370) (< ?x370 (+ ?x189 (/ 1.0 2.0)))) (= ?x370 ?x372))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x339 (* (/ 1.0 2.0) xi0)))
(let ((?x340 (+ 0.0 ?x339)))
(let ((?x258 (+ ?x340 (/ 9014.0 78125.0))))
(let ((?x306 (* 1.0 (- ?x258 ?x157))))
(let (($x333 (> (- ?x306) ?x232)))
(let (($x279 (or $x333)))
(and $x279)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:e0:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x62 (+ (* 1.0 eps) 0.0)))
 (let (($x303 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x62) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x62))))
 (let (($x12 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x62) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x62))))
 (and $x12 $x303)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x227 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x226 (+ (/ 18028.0 15625.0) ?x255)))
 (or (and (< ?x227 ?x226) (< ?x226 (+ ?x93 (/ 1.0 2.0)))) (= ?x226 ?x227))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x208 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x368 (+ (/ 39051.0 31250.0) ?x371)))
 (or (and (< ?x208 ?x368) (< ?x368 (+ ?x128 (/ 1.0 2.0)))) (= ?x368 ?x208))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x66 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x177 (+ 0.0 ?x255)))
 (or (and (< ?x66 ?x177) (< ?x177 (+ ?x162 (/ 1.0 2.0)))) (= ?x177 ?x66))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x372 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x370 (+ 0.0 ?x371)))
 (or (and (< ?x372 ?x370) (< ?x370 (+ ?x189 (/ 1.0 2.0)))) (= ?x370 ?x372))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x343 (* (/ 1.0 4.0) xi1)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x91 (+ ?x344 (/ 39051.0 312500.0))))
(let ((?x335 (* 1.0 (- ?x91 ?x158))))
(let (($x338 (> ?x335 ?x232)))
(let (($x394 (or $x338)))
(and $x394)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:e0:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x62 (+ (* 1.0 eps) 0.0)))
 (let (($x303 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x62) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x62))))
 (let (($x12 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x62) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x62))))
 (and $x12 $x303)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x227 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x226 (+ (/ 18028.0 15625.0) ?x255)))
 (or (and (< ?x227 ?x226) (< ?x226 (+ ?x93 (/ 1.0 2.0)))) (= ?x226 ?x227))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x208 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x368 (+ (/ 39051.0 31250.0) ?x371)))
 (or (and (< ?x208 ?x368) (< ?x368 (+ ?x128 (/ 1.0 2.0)))) (= ?x368 ?x208))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x66 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x177 (+ 0.0 ?x255)))
 (or (and (< ?x66 ?x177) (< ?x177 (+ ?x162 (/ 1.0 2.0)))) (= ?x177 ?x66))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x372 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x370 (+ 0.0 ?x371)))
 (or (and (< ?x372 ?x370) (< ?x370 (+ ?x189 (/ 1.0 2.0)))) (= ?x370 ?x372))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x343 (* (/ 1.0 4.0) xi1)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x91 (+ ?x344 (/ 39051.0 312500.0))))
(let ((?x335 (* 1.0 (- ?x91 ?x158))))
(let (($x336 (> (- ?x335) ?x232)))
(let (($x220 (or $x336)))
(and $x220)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:e1:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x62 (+ (* 1.0 eps) 0.0)))
 (let (($x303 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x62) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x62))))
 (let (($x12 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x62) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x62))))
 (and $x12 $x303)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x227 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x226 (+ (/ 18028.0 15625.0) ?x255)))
 (or (and (< ?x227 ?x226) (< ?x226 (+ ?x93 (/ 1.0 2.0)))) (= ?x226 ?x227))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x208 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x368 (+ (/ 39051.0 31250.0) ?x371)))
 (or (and (< ?x208 ?x368) (< ?x368 (+ ?x128 (/ 1.0 2.0)))) (= ?x368 ?x208))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x66 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x177 (+ 0.0 ?x255)))
 (or (and (< ?x66 ?x177) (< ?x177 (+ ?x162 (/ 1.0 2.0)))) (= ?x177 ?x66))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x372 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x370 (+ 0.0 ?x371)))
 (or (and (< ?x372 ?x370) (< ?x370 (+ ?x189 (/ 1.0 2.0)))) (= ?x370 ?x372))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x275 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e1_k0))))))
(let (($x351 (> ?x275 ?x232)))
(let (($x247 (or $x351)))
(and $x247))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:e1:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x62 (+ (* 1.0 eps) 0.0)))
 (let (($x303 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x62) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x62))))
 (let (($x12 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x62) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x62))))
 (and $x12 $x303)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x227 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x226 (+ (/ 18028.0 15625.0) ?x255)))
 (or (and (< ?x227 ?x226) (< ?x226 (+ ?x93 (/ 1.0 2.0)))) (= ?x226 ?x227))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x208 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x368 (+ (/ 39051.0 31250.0) ?x371)))
 (or (and (< ?x208 ?x368) (< ?x368 (+ ?x128 (/ 1.0 2.0)))) (= ?x368 ?x208))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x66 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x177 (+ 0.0 ?x255)))
 (or (and (< ?x66 ?x177) (< ?x177 (+ ?x162 (/ 1.0 2.0)))) (= ?x177 ?x66))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x372 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x370 (+ 0.0 ?x371)))
 (or (and (< ?x372 ?x370) (< ?x370 (+ ?x189 (/ 1.0 2.0)))) (= ?x370 ?x372))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x275 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e1_k0))))))
(let (($x394 (> (- ?x275) ?x232)))
(let (($x262 (or $x394)))
(and $x262))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:e1:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x62 (+ (* 1.0 eps) 0.0)))
 (let (($x303 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x62) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x62))))
 (let (($x12 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x62) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x62))))
 (and $x12 $x303)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x227 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x226 (+ (/ 18028.0 15625.0) ?x255)))
 (or (and (< ?x227 ?x226) (< ?x226 (+ ?x93 (/ 1.0 2.0)))) (= ?x226 ?x227))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x208 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x368 (+ (/ 39051.0 31250.0) ?x371)))
 (or (and (< ?x208 ?x368) (< ?x368 (+ ?x128 (/ 1.0 2.0)))) (= ?x368 ?x208))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x66 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x177 (+ 0.0 ?x255)))
 (or (and (< ?x66 ?x177) (< ?x177 (+ ?x162 (/ 1.0 2.0)))) (= ?x177 ?x66))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x372 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x370 (+ 0.0 ?x371)))
 (or (and (< ?x372 ?x370) (< ?x370 (+ ?x189 (/ 1.0 2.0)))) (= ?x370 ?x372))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x278 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e1_k1))))))
(let (($x109 (> ?x278 ?x232)))
(let (($x124 (or $x109)))
(and $x124))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:e1:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x62 (+ (* 1.0 eps) 0.0)))
 (let (($x303 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x62) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x62))))
 (let (($x12 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x62) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x62))))
 (and $x12 $x303)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x227 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x226 (+ (/ 18028.0 15625.0) ?x255)))
 (or (and (< ?x227 ?x226) (< ?x226 (+ ?x93 (/ 1.0 2.0)))) (= ?x226 ?x227))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x208 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x368 (+ (/ 39051.0 31250.0) ?x371)))
 (or (and (< ?x208 ?x368) (< ?x368 (+ ?x128 (/ 1.0 2.0)))) (= ?x368 ?x208))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x66 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x255 (* (/ 1.0 2.0) ?x31)))
 (let ((?x177 (+ 0.0 ?x255)))
 (or (and (< ?x66 ?x177) (< ?x177 (+ ?x162 (/ 1.0 2.0)))) (= ?x177 ?x66))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x372 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x371 (* (/ 1.0 4.0) ?x33)))
 (let ((?x370 (+ 0.0 ?x371)))
 (or (and (< ?x372 ?x370) (< ?x370 (+ ?x189 (/ 1.0 2.0)))) (= ?x370 ?x372))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x278 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e1_k1))))))
(let (($x271 (> (- ?x278) ?x232)))
(let (($x61 (or $x271)))
(and $x61))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:blocked
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x359 (+ (* 1.0 eps) 0.0)))
 (let (($x127 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x359) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x359))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x359) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x359))))
 (and $x230 $x127)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x201 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x118 (+ (/ 36056.0 15625.0) ?x142)))
 (or (and (< ?x201 ?x118) (< ?x118 (+ ?x93 (/ 1.0 2.0)))) (= ?x118 ?x201))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x51 (+ (/ 39051.0 15625.0) ?x165)))
 (or (and (< ?x151 ?x51) (< ?x51 (+ ?x128 (/ 1.0 2.0)))) (= ?x51 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x375 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x376 (+ 0.0 ?x142)))
 (or (and (< ?x375 ?x376) (< ?x376 (+ ?x162 (/ 1.0 2.0)))) (= ?x376 ?x375))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x279 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x251 (+ 0.0 ?x165)))
 (or (and (< ?x279 ?x251) (< ?x251 (+ ?x189 (/ 1.0 2.0)))) (= ?x251 ?x279))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
(let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x222 (and $x159 $x218)))
(let (($x94 (not $x222)))
(and $x94))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:e0:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x359 (+ (* 1.0 eps) 0.0)))
 (let (($x127 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x359) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x359))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x359) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x359))))
 (and $x230 $x127)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x201 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x118 (+ (/ 36056.0 15625.0) ?x142)))
 (or (and (< ?x201 ?x118) (< ?x118 (+ ?x93 (/ 1.0 2.0)))) (= ?x118 ?x201))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x51 (+ (/ 39051.0 15625.0) ?x165)))
 (or (and (< ?x151 ?x51) (< ?x51 (+ ?x128 (/ 1.0 2.0)))) (= ?x51 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x375 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x376 (+ 0.0 ?x142)))
 (or (and (< ?x375 ?x376) (< ?x376 (+ ?x162 (/ 1.0 2.0)))) (= ?x376 ?x375))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x279 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x251 (+ 0.0 ?x165)))
 (or (and (< ?x279 ?x251) (< ?x251 (+ ?x189 (/ 1.0 2.0)))) (= ?x251 ?x279))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x339 (* (/ 1.0 2.0) xi0)))
(let ((?x340 (+ 0.0 ?x339)))
(let ((?x46 (+ ?x340 (/ 18028.0 78125.0))))
(let ((?x302 (* 1.0 (- ?x46 ?x157))))
(let (($x329 (> ?x302 ?x232)))
(let (($x373 (or $x329)))
(and $x373)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:e0:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x359 (+ (* 1.0 eps) 0.0)))
 (let (($x127 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x359) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x359))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x359) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x359))))
 (and $x230 $x127)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x201 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x118 (+ (/ 36056.0 15625.0) ?x142)))
 (or (and (< ?x201 ?x118) (< ?x118 (+ ?x93 (/ 1.0 2.0)))) (= ?x118 ?x201))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x51 (+ (/ 39051.0 15625.0) ?x165)))
 (or (and (< ?x151 ?x51) (< ?x51 (+ ?x128 (/ 1.0 2.0)))) (= ?x51 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x375 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x376 (+ 0.0 ?x142)))
 (or (and (< ?x375 ?x376) (< ?x376 (+ ?x162 (/ 1.0 2.0)))) (= ?x376 ?x375))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x279 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x251 (+ 0.0 ?x165)))
 (or (and (< ?x279 ?x251) (< ?x251 (+ ?x189 (/ 1.0 2.0)))) (= ?x251 ?x279))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x339 (* (/ 1.0 2.0) xi0)))
(let ((?x340 (+ 0.0 ?x339)))
(let ((?x46 (+ ?x340 (/ 18028.0 78125.0))))
(let ((?x302 (* 1.0 (- ?x46 ?x157))))
(let (($x358 (> (- ?x302) ?x232)))
(let (($x49 (or $x358)))
(and $x49)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:e0:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x359 (+ (* 1.0 eps) 0.0)))
 (let (($x127 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x359) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x359))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x359) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x359))))
 (and $x230 $x127)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x201 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x118 (+ (/ 36056.0 15625.0) ?x142)))
 (or (and (< ?x201 ?x118) (< ?x118 (+ ?x93 (/ 1.0 2.0)))) (= ?x118 ?x201))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x51 (+ (/ 39051.0 15625.0) ?x165)))
 (or (and (< ?x151 ?x51) (< ?x51 (+ ?x128 (/ 1.0 2.0)))) (= ?x51 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x375 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x376 (+ 0.0 ?x142)))
 (or (and (< ?x375 ?x376) (< ?x376 (+ ?x162 (/ 1.0 2.0)))) (= ?x376 ?x375))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x279 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x251 (+ 0.0 ?x165)))
 (or (and (< ?x279 ?x251) (< ?x251 (+ ?x189 (/ 1.0 2.0)))) (= ?x251 ?x279))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x343 (* (/ 1.0 4.0) xi1)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x47 (+ ?x344 (/ 39051.0 156250.0))))
(let ((?x363 (* 1.0 (- ?x47 ?x158))))
(let (($x11 (> ?x363 ?x232)))
(let (($x237 (or $x11)))
(and $x237)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:e0:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x359 (+ (* 1.0 eps) 0.0)))
 (let (($x127 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x359) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x359))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x359) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x359))))
 (and $x230 $x127)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x201 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x118 (+ (/ 36056.0 15625.0) ?x142)))
 (or (and (< ?x201 ?x118) (< ?x118 (+ ?x93 (/ 1.0 2.0)))) (= ?x118 ?x201))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x51 (+ (/ 39051.0 15625.0) ?x165)))
 (or (and (< ?x151 ?x51) (< ?x51 (+ ?x128 (/ 1.0 2.0)))) (= ?x51 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x375 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x376 (+ 0.0 ?x142)))
 (or (and (< ?x375 ?x376) (< ?x376 (+ ?x162 (/ 1.0 2.0)))) (= ?x376 ?x375))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x279 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x251 (+ 0.0 ?x165)))
 (or (and (< ?x279 ?x251) (< ?x251 (+ ?x189 (/ 1.0 2.0)))) (= ?x251 ?x279))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x343 (* (/ 1.0 4.0) xi1)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x47 (+ ?x344 (/ 39051.0 156250.0))))
(let ((?x363 (* 1.0 (- ?x47 ?x158))))
(let (($x59 (> (- ?x363) ?x232)))
(let (($x276 (or $x59)))
(and $x276)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:e1:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x359 (+ (* 1.0 eps) 0.0)))
 (let (($x127 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x359) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x359))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x359) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x359))))
 (and $x230 $x127)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x201 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x118 (+ (/ 36056.0 15625.0) ?x142)))
 (or (and (< ?x201 ?x118) (< ?x118 (+ ?x93 (/ 1.0 2.0)))) (= ?x118 ?x201))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x51 (+ (/ 39051.0 15625.0) ?x165)))
 (or (and (< ?x151 ?x51) (< ?x51 (+ ?x128 (/ 1.0 2.0)))) (= ?x51 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x375 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x376 (+ 0.0 ?x142)))
 (or (and (< ?x375 ?x376) (< ?x376 (+ ?x162 (/ 1.0 2.0)))) (= ?x376 ?x375))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x279 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x251 (+ 0.0 ?x165)))
 (or (and (< ?x279 ?x251) (< ?x251 (+ ?x189 (/ 1.0 2.0)))) (= ?x251 ?x279))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x62 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e1_k0))))))
(let (($x199 (> ?x62 ?x232)))
(let (($x72 (or $x199)))
(and $x72))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:e1:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x359 (+ (* 1.0 eps) 0.0)))
 (let (($x127 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x359) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x359))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x359) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x359))))
 (and $x230 $x127)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x201 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x118 (+ (/ 36056.0 15625.0) ?x142)))
 (or (and (< ?x201 ?x118) (< ?x118 (+ ?x93 (/ 1.0 2.0)))) (= ?x118 ?x201))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x51 (+ (/ 39051.0 15625.0) ?x165)))
 (or (and (< ?x151 ?x51) (< ?x51 (+ ?x128 (/ 1.0 2.0)))) (= ?x51 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x375 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x376 (+ 0.0 ?x142)))
 (or (and (< ?x375 ?x376) (< ?x376 (+ ?x162 (/ 1.0 2.0)))) (= ?x376 ?x375))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x279 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x251 (+ 0.0 ?x165)))
 (or (and (< ?x279 ?x251) (< ?x251 (+ ?x189 (/ 1.0 2.0)))) (= ?x251 ?x279))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x62 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e1_k0))))))
(let (($x237 (> (- ?x62) ?x232)))
(let (($x41 (or $x237)))
(and $x41))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:e1:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x359 (+ (* 1.0 eps) 0.0)))
 (let (($x127 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x359) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x359))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x359) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x359))))
 (and $x230 $x127)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x201 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x118 (+ (/ 36056.0 15625.0) ?x142)))
 (or (and (< ?x201 ?x118) (< ?x118 (+ ?x93 (/ 1.0 2.0)))) (= ?x118 ?x201))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x51 (+ (/ 39051.0 15625.0) ?x165)))
 (or (and (< ?x151 ?x51) (< ?x51 (+ ?x128 (/ 1.0 2.0)))) (= ?x51 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x375 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x376 (+ 0.0 ?x142)))
 (or (and (< ?x375 ?x376) (< ?x376 (+ ?x162 (/ 1.0 2.0)))) (= ?x376 ?x375))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x279 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x251 (+ 0.0 ?x165)))
 (or (and (< ?x279 ?x251) (< ?x251 (+ ?x189 (/ 1.0 2.0)))) (= ?x251 ?x279))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x115 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e1_k1))))))
(let (($x274 (> ?x115 ?x232)))
(let (($x253 (or $x274)))
(and $x253))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:e1:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x359 (+ (* 1.0 eps) 0.0)))
 (let (($x127 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x359) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x359))))
 (let (($x230 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x359) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x359))))
 (and $x230 $x127)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x201 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x118 (+ (/ 36056.0 15625.0) ?x142)))
 (or (and (< ?x201 ?x118) (< ?x118 (+ ?x93 (/ 1.0 2.0)))) (= ?x118 ?x201))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x151 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x51 (+ (/ 39051.0 15625.0) ?x165)))
 (or (and (< ?x151 ?x51) (< ?x51 (+ ?x128 (/ 1.0 2.0)))) (= ?x51 ?x151))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x375 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x142 (* (/ 1.0 2.0) ?x31)))
 (let ((?x376 (+ 0.0 ?x142)))
 (or (and (< ?x375 ?x376) (< ?x376 (+ ?x162 (/ 1.0 2.0)))) (= ?x376 ?x375))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x279 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x165 (* (/ 1.0 4.0) ?x33)))
 (let ((?x251 (+ 0.0 ?x165)))
 (or (and (< ?x279 ?x251) (< ?x251 (+ ?x189 (/ 1.0 2.0)))) (= ?x251 ?x279))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x115 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e1_k1))))))
(let (($x322 (> (- ?x115) ?x232)))
(let (($x105 (or $x322)))
(and $x105))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:blocked
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x223 (+ (* 1.0 eps) 0.0)))
 (let (($x260 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x223) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x223))))
 (let (($x86 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x223) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x223))))
 (and $x86 $x260)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x152 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x152 ?x366) (< ?x366 (+ ?x93 (/ 1.0 2.0)))) (= ?x366 ?x152))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x305 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x305 ?x392) (< ?x392 (+ ?x128 (/ 1.0 2.0)))) (= ?x392 ?x305))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x369 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x369 ?x366) (< ?x366 (+ ?x162 (/ 1.0 2.0)))) (= ?x366 ?x369))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x64 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x64 ?x392) (< ?x392 (+ ?x189 (/ 1.0 2.0)))) (= ?x392 ?x64))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
(let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x222 (and $x159 $x218)))
(let (($x130 (not $x222)))
(and $x130))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:e0:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x223 (+ (* 1.0 eps) 0.0)))
 (let (($x260 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x223) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x223))))
 (let (($x86 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x223) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x223))))
 (and $x86 $x260)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x152 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x152 ?x366) (< ?x366 (+ ?x93 (/ 1.0 2.0)))) (= ?x366 ?x152))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x305 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x305 ?x392) (< ?x392 (+ ?x128 (/ 1.0 2.0)))) (= ?x392 ?x305))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x369 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x369 ?x366) (< ?x366 (+ ?x162 (/ 1.0 2.0)))) (= ?x366 ?x369))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x64 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x64 ?x392) (< ?x392 (+ ?x189 (/ 1.0 2.0)))) (= ?x392 ?x64))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x334 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x236 (* 1.0 (- ?x334 ?x157))))
(let (($x254 (> ?x236 ?x232)))
(let (($x228 (or $x254)))
(and $x228)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:e0:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x223 (+ (* 1.0 eps) 0.0)))
 (let (($x260 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x223) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x223))))
 (let (($x86 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x223) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x223))))
 (and $x86 $x260)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x152 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x152 ?x366) (< ?x366 (+ ?x93 (/ 1.0 2.0)))) (= ?x366 ?x152))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x305 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x305 ?x392) (< ?x392 (+ ?x128 (/ 1.0 2.0)))) (= ?x392 ?x305))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x369 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x369 ?x366) (< ?x366 (+ ?x162 (/ 1.0 2.0)))) (= ?x366 ?x369))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x64 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x64 ?x392) (< ?x392 (+ ?x189 (/ 1.0 2.0)))) (= ?x392 ?x64))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x334 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x236 (* 1.0 (- ?x334 ?x157))))
(let (($x384 (> (- ?x236) ?x232)))
(let (($x226 (or $x384)))
(and $x226)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:e0:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x223 (+ (* 1.0 eps) 0.0)))
 (let (($x260 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x223) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x223))))
 (let (($x86 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x223) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x223))))
 (and $x86 $x260)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x152 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x152 ?x366) (< ?x366 (+ ?x93 (/ 1.0 2.0)))) (= ?x366 ?x152))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x305 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x305 ?x392) (< ?x392 (+ ?x128 (/ 1.0 2.0)))) (= ?x392 ?x305))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x369 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x369 ?x366) (< ?x366 (+ ?x162 (/ 1.0 2.0)))) (= ?x366 ?x369))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x64 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x64 ?x392) (< ?x392 (+ ?x189 (/ 1.0 2.0)))) (= ?x392 ?x64))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x338 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x277 (* 1.0 (- ?x338 ?x158))))
(let (($x181 (> ?x277 ?x232)))
(let (($x190 (or $x181)))
(and $x190)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:e0:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x223 (+ (* 1.0 eps) 0.0)))
 (let (($x260 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x223) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x223))))
 (let (($x86 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x223) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x223))))
 (and $x86 $x260)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x152 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x152 ?x366) (< ?x366 (+ ?x93 (/ 1.0 2.0)))) (= ?x366 ?x152))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x305 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x305 ?x392) (< ?x392 (+ ?x128 (/ 1.0 2.0)))) (= ?x392 ?x305))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x369 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x369 ?x366) (< ?x366 (+ ?x162 (/ 1.0 2.0)))) (= ?x366 ?x369))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x64 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x64 ?x392) (< ?x392 (+ ?x189 (/ 1.0 2.0)))) (= ?x392 ?x64))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x338 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x277 (* 1.0 (- ?x338 ?x158))))
(let (($x106 (> (- ?x277) ?x232)))
(let (($x44 (or $x106)))
(and $x44)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:e1:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x223 (+ (* 1.0 eps) 0.0)))
 (let (($x260 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x223) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x223))))
 (let (($x86 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x223) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x223))))
 (and $x86 $x260)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x152 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x152 ?x366) (< ?x366 (+ ?x93 (/ 1.0 2.0)))) (= ?x366 ?x152))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x305 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x305 ?x392) (< ?x392 (+ ?x128 (/ 1.0 2.0)))) (= ?x392 ?x305))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x369 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x369 ?x366) (< ?x366 (+ ?x162 (/ 1.0 2.0)))) (= ?x366 ?x369))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x64 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x64 ?x392) (< ?x392 (+ ?x189 (/ 1.0 2.0)))) (= ?x392 ?x64))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x162 (to_real s0_e1_k0)))
(let ((?x216 (* (/ 1.0 10.0) ?x162)))
(let ((?x334 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x359 (* 1.0 (- ?x334 ?x216))))
(let (($x23 (> ?x359 ?x232)))
(let (($x280 (or $x23)))
(and $x280)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:e1:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x223 (+ (* 1.0 eps) 0.0)))
 (let (($x260 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x223) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x223))))
 (let (($x86 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x223) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x223))))
 (and $x86 $x260)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x152 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x152 ?x366) (< ?x366 (+ ?x93 (/ 1.0 2.0)))) (= ?x366 ?x152))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x305 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x305 ?x392) (< ?x392 (+ ?x128 (/ 1.0 2.0)))) (= ?x392 ?x305))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x369 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x369 ?x366) (< ?x366 (+ ?x162 (/ 1.0 2.0)))) (= ?x366 ?x369))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x64 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x64 ?x392) (< ?x392 (+ ?x189 (/ 1.0 2.0)))) (= ?x392 ?x64))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x162 (to_real s0_e1_k0)))
(let ((?x216 (* (/ 1.0 10.0) ?x162)))
(let ((?x334 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x359 (* 1.0 (- ?x334 ?x216))))
(let (($x190 (> (- ?x359) ?x232)))
(let (($x21 (or $x190)))
(and $x21)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:e1:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x223 (+ (* 1.0 eps) 0.0)))
 (let (($x260 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x223) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x223))))
 (let (($x86 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x223) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x223))))
 (and $x86 $x260)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x152 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x152 ?x366) (< ?x366 (+ ?x93 (/ 1.0 2.0)))) (= ?x366 ?x152))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x305 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x305 ?x392) (< ?x392 (+ ?x128 (/ 1.0 2.0)))) (= ?x392 ?x305))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x369 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x369 ?x366) (< ?x366 (+ ?x162 (/ 1.0 2.0)))) (= ?x366 ?x369))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x64 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x64 ?x392) (< ?x392 (+ ?x189 (/ 1.0 2.0)))) (= ?x392 ?x64))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x189 (to_real s0_e1_k1)))
(let ((?x217 (* (/ 1.0 10.0) ?x189)))
(let ((?x338 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x82 (* 1.0 (- ?x338 ?x217))))
(let (($x73 (> ?x82 ?x232)))
(let (($x171 (or $x73)))
(and $x171)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:e1:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x223 (+ (* 1.0 eps) 0.0)))
 (let (($x260 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x223) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x223))))
 (let (($x86 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x223) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x223))))
 (and $x86 $x260)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x152 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x152 ?x366) (< ?x366 (+ ?x93 (/ 1.0 2.0)))) (= ?x366 ?x152))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x305 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x305 ?x392) (< ?x392 (+ ?x128 (/ 1.0 2.0)))) (= ?x392 ?x305))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x369 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x246 (* (/ 1.0 2.0) ?x31)))
 (let ((?x366 (+ (/ 18028.0 15625.0) ?x246)))
 (or (and (< ?x369 ?x366) (< ?x366 (+ ?x162 (/ 1.0 2.0)))) (= ?x366 ?x369))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x64 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x191 (* (/ 1.0 4.0) ?x33)))
 (let ((?x392 (+ (/ 39051.0 31250.0) ?x191)))
 (or (and (< ?x64 ?x392) (< ?x392 (+ ?x189 (/ 1.0 2.0)))) (= ?x392 ?x64))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x189 (to_real s0_e1_k1)))
(let ((?x217 (* (/ 1.0 10.0) ?x189)))
(let ((?x338 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x82 (* 1.0 (- ?x338 ?x217))))
(let (($x12 (> (- ?x82) ?x232)))
(let (($x243 (or $x12)))
(and $x243)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:blocked
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x385 (+ (* 1.0 eps) 0.0)))
 (let (($x148 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x385) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x385))))
 (let (($x337 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x385) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x385))))
 (and $x337 $x148)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x57 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x57 ?x141) (< ?x141 (+ ?x93 (/ 1.0 2.0)))) (= ?x141 ?x57))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x182 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x182 ?x264) (< ?x264 (+ ?x128 (/ 1.0 2.0)))) (= ?x264 ?x182))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x124 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x124 ?x141) (< ?x141 (+ ?x162 (/ 1.0 2.0)))) (= ?x141 ?x124))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x143 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x143 ?x264) (< ?x264 (+ ?x189 (/ 1.0 2.0)))) (= ?x264 ?x143))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
(let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x222 (and $x159 $x218)))
(let (($x327 (not $x222)))
(and $x327))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:e0:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x385 (+ (* 1.0 eps) 0.0)))
 (let (($x148 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x385) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x385))))
 (let (($x337 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x385) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x385))))
 (and $x337 $x148)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x57 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x57 ?x141) (< ?x141 (+ ?x93 (/ 1.0 2.0)))) (= ?x141 ?x57))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x182 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x182 ?x264) (< ?x264 (+ ?x128 (/ 1.0 2.0)))) (= ?x264 ?x182))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x124 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x124 ?x141) (< ?x141 (+ ?x162 (/ 1.0 2.0)))) (= ?x141 ?x124))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x143 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x143 ?x264) (< ?x264 (+ ?x189 (/ 1.0 2.0)))) (= ?x264 ?x143))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x11 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x334 (* 1.0 (- ?x11 ?x157))))
(let (($x230 (> ?x334 ?x232)))
(let (($x265 (or $x230)))
(and $x265)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:e0:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x385 (+ (* 1.0 eps) 0.0)))
 (let (($x148 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x385) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x385))))
 (let (($x337 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x385) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x385))))
 (and $x337 $x148)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x57 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x57 ?x141) (< ?x141 (+ ?x93 (/ 1.0 2.0)))) (= ?x141 ?x57))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x182 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x182 ?x264) (< ?x264 (+ ?x128 (/ 1.0 2.0)))) (= ?x264 ?x182))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x124 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x124 ?x141) (< ?x141 (+ ?x162 (/ 1.0 2.0)))) (= ?x141 ?x124))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x143 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x143 ?x264) (< ?x264 (+ ?x189 (/ 1.0 2.0)))) (= ?x264 ?x143))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x11 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x334 (* 1.0 (- ?x11 ?x157))))
(let (($x362 (> (- ?x334) ?x232)))
(let (($x12 (or $x362)))
(and $x12)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:e0:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x385 (+ (* 1.0 eps) 0.0)))
 (let (($x148 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x385) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x385))))
 (let (($x337 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x385) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x385))))
 (and $x337 $x148)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x57 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x57 ?x141) (< ?x141 (+ ?x93 (/ 1.0 2.0)))) (= ?x141 ?x57))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x182 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x182 ?x264) (< ?x264 (+ ?x128 (/ 1.0 2.0)))) (= ?x264 ?x182))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x124 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x124 ?x141) (< ?x141 (+ ?x162 (/ 1.0 2.0)))) (= ?x141 ?x124))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x143 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x143 ?x264) (< ?x264 (+ ?x189 (/ 1.0 2.0)))) (= ?x264 ?x143))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x59 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x394 (* 1.0 (- ?x59 ?x158))))
(let (($x260 (> ?x394 ?x232)))
(let (($x321 (or $x260)))
(and $x321)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:e0:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x385 (+ (* 1.0 eps) 0.0)))
 (let (($x148 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x385) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x385))))
 (let (($x337 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x385) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x385))))
 (and $x337 $x148)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x57 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x57 ?x141) (< ?x141 (+ ?x93 (/ 1.0 2.0)))) (= ?x141 ?x57))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x182 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x182 ?x264) (< ?x264 (+ ?x128 (/ 1.0 2.0)))) (= ?x264 ?x182))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x124 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x124 ?x141) (< ?x141 (+ ?x162 (/ 1.0 2.0)))) (= ?x141 ?x124))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x143 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x143 ?x264) (< ?x264 (+ ?x189 (/ 1.0 2.0)))) (= ?x264 ?x143))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x59 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x394 (* 1.0 (- ?x59 ?x158))))
(let (($x351 (> (- ?x394) ?x232)))
(let (($x380 (or $x351)))
(and $x380)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:e1:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x385 (+ (* 1.0 eps) 0.0)))
 (let (($x148 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x385) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x385))))
 (let (($x337 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x385) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x385))))
 (and $x337 $x148)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x57 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x57 ?x141) (< ?x141 (+ ?x93 (/ 1.0 2.0)))) (= ?x141 ?x57))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x182 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x182 ?x264) (< ?x264 (+ ?x128 (/ 1.0 2.0)))) (= ?x264 ?x182))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x124 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x124 ?x141) (< ?x141 (+ ?x162 (/ 1.0 2.0)))) (= ?x141 ?x124))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x143 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x143 ?x264) (< ?x264 (+ ?x189 (/ 1.0 2.0)))) (= ?x264 ?x143))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x162 (to_real s0_e1_k0)))
(let ((?x216 (* (/ 1.0 10.0) ?x162)))
(let ((?x11 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x371 (* 1.0 (- ?x11 ?x216))))
(let (($x235 (> ?x371 ?x232)))
(let (($x327 (or $x235)))
(and $x327)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:e1:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x385 (+ (* 1.0 eps) 0.0)))
 (let (($x148 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x385) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x385))))
 (let (($x337 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x385) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x385))))
 (and $x337 $x148)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x57 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x57 ?x141) (< ?x141 (+ ?x93 (/ 1.0 2.0)))) (= ?x141 ?x57))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x182 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x182 ?x264) (< ?x264 (+ ?x128 (/ 1.0 2.0)))) (= ?x264 ?x182))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x124 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x124 ?x141) (< ?x141 (+ ?x162 (/ 1.0 2.0)))) (= ?x141 ?x124))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x143 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x143 ?x264) (< ?x264 (+ ?x189 (/ 1.0 2.0)))) (= ?x264 ?x143))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x162 (to_real s0_e1_k0)))
(let ((?x216 (* (/ 1.0 10.0) ?x162)))
(let ((?x11 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x371 (* 1.0 (- ?x11 ?x216))))
(let (($x321 (> (- ?x371) ?x232)))
(let (($x51 (or $x321)))
(and $x51)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:e1:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x385 (+ (* 1.0 eps) 0.0)))
 (let (($x148 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x385) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x385))))
 (let (($x337 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x385) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x385))))
 (and $x337 $x148)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x57 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x57 ?x141) (< ?x141 (+ ?x93 (/ 1.0 2.0)))) (= ?x141 ?x57))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x182 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x182 ?x264) (< ?x264 (+ ?x128 (/ 1.0 2.0)))) (= ?x264 ?x182))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x124 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x124 ?x141) (< ?x141 (+ ?x162 (/ 1.0 2.0)))) (= ?x141 ?x124))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x143 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x143 ?x264) (< ?x264 (+ ?x189 (/ 1.0 2.0)))) (= ?x264 ?x143))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x189 (to_real s0_e1_k1)))
(let ((?x217 (* (/ 1.0 10.0) ?x189)))
(let ((?x59 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x118 (* 1.0 (- ?x59 ?x217))))
(let (($x142 (> ?x118 ?x232)))
(let (($x302 (or $x142)))
(and $x302)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:e1:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x385 (+ (* 1.0 eps) 0.0)))
 (let (($x148 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x385) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x385))))
 (let (($x337 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x385) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x385))))
 (and $x337 $x148)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x57 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x57 ?x141) (< ?x141 (+ ?x93 (/ 1.0 2.0)))) (= ?x141 ?x57))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x182 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x182 ?x264) (< ?x264 (+ ?x128 (/ 1.0 2.0)))) (= ?x264 ?x182))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x124 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x94 (* (/ 1.0 2.0) ?x31)))
 (let ((?x141 (+ (/ 36056.0 15625.0) ?x94)))
 (or (and (< ?x124 ?x141) (< ?x141 (+ ?x162 (/ 1.0 2.0)))) (= ?x141 ?x124))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x143 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x149 (* (/ 1.0 4.0) ?x33)))
 (let ((?x264 (+ (/ 39051.0 15625.0) ?x149)))
 (or (and (< ?x143 ?x264) (< ?x264 (+ ?x189 (/ 1.0 2.0)))) (= ?x264 ?x143))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x189 (to_real s0_e1_k1)))
(let ((?x217 (* (/ 1.0 10.0) ?x189)))
(let ((?x59 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x118 (* 1.0 (- ?x59 ?x217))))
(let (($x262 (> (- ?x118) ?x232)))
(let (($x338 (or $x262)))
(and $x338)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u0:blocked
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x227 (+ (* 1.0 eps) 0.0)))
 (let (($x43 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x227) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x227))))
 (let (($x10 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x227) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x227))))
 (and $x10 $x43)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x301 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x100 (* (/ 1.0 2.0) ?x31)))
 (let ((?x13 (+ (/ 18028.0 15625.0) ?x100)))
 (or (and (< ?x301 ?x13) (< ?x13 (+ ?x93 (/ 1.0 2.0)))) (= ?x13 ?x301))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x78 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x391 (* (/ 1.0 4.0) ?x33)))
 (let ((?x111 (+ (/ 39051.0 31250.0) ?x391)))
 (or (and (< ?x78 ?x111) (< ?x111 (+ ?x128 (/ 1.0 2.0)))) (= ?x111 ?x78))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x325 (and $x159)))
(let (($x222 (not $x325)))
(and $x222)))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u0:e0:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x227 (+ (* 1.0 eps) 0.0)))
 (let (($x43 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x227) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x227))))
 (let (($x10 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x227) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x227))))
 (and $x10 $x43)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x301 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x100 (* (/ 1.0 2.0) ?x31)))
 (let ((?x13 (+ (/ 18028.0 15625.0) ?x100)))
 (or (and (< ?x301 ?x13) (< ?x13 (+ ?x93 (/ 1.0 2.0)))) (= ?x13 ?x301))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x78 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x391 (* (/ 1.0 4.0) ?x33)))
 (let ((?x111 (+ (/ 39051.0 31250.0) ?x391)))
 (or (and (< ?x78 ?x111) (< ?x111 (+ ?x128 (/ 1.0 2.0)))) (= ?x111 ?x78))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x53 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x186 (* 1.0 (- ?x53 ?x157))))
(let (($x187 (> ?x186 ?x232)))
(let (($x363 (or $x187)))
(and $x363)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u0:e0:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x227 (+ (* 1.0 eps) 0.0)))
 (let (($x43 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x227) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x227))))
 (let (($x10 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x227) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x227))))
 (and $x10 $x43)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x301 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x100 (* (/ 1.0 2.0) ?x31)))
 (let ((?x13 (+ (/ 18028.0 15625.0) ?x100)))
 (or (and (< ?x301 ?x13) (< ?x13 (+ ?x93 (/ 1.0 2.0)))) (= ?x13 ?x301))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x78 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x391 (* (/ 1.0 4.0) ?x33)))
 (let ((?x111 (+ (/ 39051.0 31250.0) ?x391)))
 (or (and (< ?x78 ?x111) (< ?x111 (+ ?x128 (/ 1.0 2.0)))) (= ?x111 ?x78))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x53 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x186 (* 1.0 (- ?x53 ?x157))))
(let (($x213 (> (- ?x186) ?x232)))
(let (($x11 (or $x213)))
(and $x11)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u0:e0:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x227 (+ (* 1.0 eps) 0.0)))
 (let (($x43 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x227) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x227))))
 (let (($x10 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x227) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x227))))
 (and $x10 $x43)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x301 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x100 (* (/ 1.0 2.0) ?x31)))
 (let ((?x13 (+ (/ 18028.0 15625.0) ?x100)))
 (or (and (< ?x301 ?x13) (< ?x13 (+ ?x93 (/ 1.0 2.0)))) (= ?x13 ?x301))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x78 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x391 (* (/ 1.0 4.0) ?x33)))
 (let ((?x111 (+ (/ 39051.0 31250.0) ?x391)))
 (or (and (< ?x78 ?x111) (< ?x111 (+ ?x128 (/ 1.0 2.0)))) (= ?x111 ?x78))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x62 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x215 (* 1.0 (- ?x62 ?x158))))
(let (($x218 (> ?x215 ?x232)))
(let (($x369 (or $x218)))
(and $x369)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u0:e0:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x227 (+ (* 1.0 eps) 0.0)))
 (let (($x43 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x227) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x227))))
 (let (($x10 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x227) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x227))))
 (and $x10 $x43)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x301 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x100 (* (/ 1.0 2.0) ?x31)))
 (let ((?x13 (+ (/ 18028.0 15625.0) ?x100)))
 (or (and (< ?x301 ?x13) (< ?x13 (+ ?x93 (/ 1.0 2.0)))) (= ?x13 ?x301))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x78 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x391 (* (/ 1.0 4.0) ?x33)))
 (let ((?x111 (+ (/ 39051.0 31250.0) ?x391)))
 (or (and (< ?x78 ?x111) (< ?x111 (+ ?x128 (/ 1.0 2.0)))) (= ?x111 ?x78))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x62 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x215 (* 1.0 (- ?x62 ?x158))))
(let (($x216 (> (- ?x215) ?x232)))
(let (($x338 (or $x216)))
(and $x338)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u1:blocked
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x292 (+ (* 1.0 eps) 0.0)))
 (let (($x182 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x292) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x292))))
 (let (($x212 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x292) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x292))))
 (and $x212 $x182)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x304 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x375 (* (/ 1.0 2.0) ?x31)))
 (let ((?x251 (+ (/ 36056.0 15625.0) ?x375)))
 (or (and (< ?x304 ?x251) (< ?x251 (+ ?x93 (/ 1.0 2.0)))) (= ?x251 ?x304))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x161 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x201 (* (/ 1.0 4.0) ?x33)))
 (let ((?x306 (+ (/ 39051.0 15625.0) ?x201)))
 (or (and (< ?x161 ?x306) (< ?x306 (+ ?x128 (/ 1.0 2.0)))) (= ?x306 ?x161))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x325 (and $x159)))
(let (($x47 (not $x325)))
(and $x47)))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u1:e0:coord0:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x292 (+ (* 1.0 eps) 0.0)))
 (let (($x182 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x292) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x292))))
 (let (($x212 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x292) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x292))))
 (and $x212 $x182)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x304 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x375 (* (/ 1.0 2.0) ?x31)))
 (let ((?x251 (+ (/ 36056.0 15625.0) ?x375)))
 (or (and (< ?x304 ?x251) (< ?x251 (+ ?x93 (/ 1.0 2.0)))) (= ?x251 ?x304))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x161 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x201 (* (/ 1.0 4.0) ?x33)))
 (let ((?x306 (+ (/ 39051.0 15625.0) ?x201)))
 (or (and (< ?x161 ?x306) (< ?x306 (+ ?x128 (/ 1.0 2.0)))) (= ?x306 ?x161))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x223 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x53 (* 1.0 (- ?x223 ?x157))))
(let (($x59 (> ?x53 ?x232)))
(let (($x149 (or $x59)))
(and $x149)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u1:e0:coord0:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x292 (+ (* 1.0 eps) 0.0)))
 (let (($x182 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x292) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x292))))
 (let (($x212 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x292) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x292))))
 (and $x212 $x182)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x304 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x375 (* (/ 1.0 2.0) ?x31)))
 (let ((?x251 (+ (/ 36056.0 15625.0) ?x375)))
 (or (and (< ?x304 ?x251) (< ?x251 (+ ?x93 (/ 1.0 2.0)))) (= ?x251 ?x304))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x161 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x201 (* (/ 1.0 4.0) ?x33)))
 (let ((?x306 (+ (/ 39051.0 15625.0) ?x201)))
 (or (and (< ?x161 ?x306) (< ?x306 (+ ?x128 (/ 1.0 2.0)))) (= ?x306 ?x161))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x223 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x53 (* 1.0 (- ?x223 ?x157))))
(let (($x281 (> (- ?x53) ?x232)))
(let (($x140 (or $x281)))
(and $x140)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u1:e0:coord1:+
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x292 (+ (* 1.0 eps) 0.0)))
 (let (($x182 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x292) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x292))))
 (let (($x212 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x292) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x292))))
 (and $x212 $x182)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x304 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x375 (* (/ 1.0 2.0) ?x31)))
 (let ((?x251 (+ (/ 36056.0 15625.0) ?x375)))
 (or (and (< ?x304 ?x251) (< ?x251 (+ ?x93 (/ 1.0 2.0)))) (= ?x251 ?x304))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x161 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x201 (* (/ 1.0 4.0) ?x33)))
 (let ((?x306 (+ (/ 39051.0 15625.0) ?x201)))
 (or (and (< ?x161 ?x306) (< ?x306 (+ ?x128 (/ 1.0 2.0)))) (= ?x306 ?x161))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x148 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x332 (* 1.0 (- ?x148 ?x158))))
(let (($x164 (> ?x332 ?x232)))
(let (($x225 (or $x164)))
(and $x225)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u1:e0:coord1:-
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x292 (+ (* 1.0 eps) 0.0)))
 (let (($x182 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x292) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x292))))
 (let (($x212 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x292) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x292))))
 (and $x212 $x182)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x304 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x375 (* (/ 1.0 2.0) ?x31)))
 (let ((?x251 (+ (/ 36056.0 15625.0) ?x375)))
 (or (and (< ?x304 ?x251) (< ?x251 (+ ?x93 (/ 1.0 2.0)))) (= ?x251 ?x304))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x161 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x201 (* (/ 1.0 4.0) ?x33)))
 (let ((?x306 (+ (/ 39051.0 15625.0) ?x201)))
 (or (and (< ?x161 ?x306) (< ?x306 (+ ?x128 (/ 1.0 2.0)))) (= ?x306 ?x161))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x232 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x148 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x332 (* 1.0 (- ?x148 ?x158))))
(let (($x308 (> (- ?x332) ?x232)))
(let (($x385 (or $x308)))
(and $x385)))))))))
(check-sat)

