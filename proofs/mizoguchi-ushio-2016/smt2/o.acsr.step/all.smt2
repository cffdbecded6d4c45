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
(let (($x240 (> (* 1.0 (- ?x342 ?x157)) ?x232)))
(let (($x257 (or $x240)))
(and $x257))))))))))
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
(let (($x82 (> (- (* 1.0 (- ?x342 ?x157))) ?x232)))
(let (($x172 (or $x82)))
(and $x172))))))))))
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
(let (($x257 (> (* 1.0 (- ?x346 ?x158)) ?x232)))
(let (($x68 (or $x257)))
(and $x68))))))))))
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
(let (($x82 (> (- (* 1.0 (- ?x346 ?x158))) ?x232)))
(let (($x102 (or $x82)))
(and $x102))))))))))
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
(let (($x257 (> (* 1.0 (- ?x342 ?x216)) ?x232)))
(let (($x68 (or $x257)))
(and $x68))))))))))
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
(let (($x207 (> (- (* 1.0 (- ?x342 ?x216))) ?x232)))
(let (($x240 (or $x207)))
(and $x240))))))))))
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
(let (($x68 (> (* 1.0 (- ?x346 ?x217)) ?x232)))
(let (($x316 (or $x68)))
(and $x316))))))))))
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
(let (($x207 (> (- (* 1.0 (- ?x346 ?x217))) ?x232)))
(let (($x70 (or $x207)))
(and $x70))))))))))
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
(let ((?x267 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e2_k0))))))
(let (($x68 (> ?x267 ?x232)))
(let (($x316 (or $x68)))
(and $x316))))))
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
(let ((?x267 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e2_k0))))))
(let (($x291 (> (- ?x267) ?x232)))
(let (($x205 (or $x291)))
(and $x205))))))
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
(let ((?x68 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e2_k1))))))
(let (($x316 (> ?x68 ?x232)))
(let (($x292 (or $x316)))
(and $x292))))))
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
(let ((?x68 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e2_k1))))))
(let (($x205 (> (- ?x68) ?x232)))
(let (($x299 (or $x205)))
(and $x299))))))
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
(let ((?x257 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e3_k0))))))
(let (($x316 (> ?x257 ?x232)))
(let (($x292 (or $x316)))
(and $x292))))))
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
(let ((?x257 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e3_k0))))))
(let (($x178 (> (- ?x257) ?x232)))
(let (($x291 (or $x178)))
(and $x291))))))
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
(let ((?x316 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e3_k1))))))
(let (($x292 (> ?x316 ?x232)))
(let (($x319 (or $x292)))
(and $x319))))))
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
(let ((?x316 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e3_k1))))))
(let (($x291 (> (- ?x316) ?x232)))
(let (($x205 (or $x291)))
(and $x205))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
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
(let (($x171 (and $x159 $x218 $x279 $x338)))
(let (($x232 (not $x171)))
(and $x232))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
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
 (let ((?x231 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x339 (* (/ 1.0 2.0) xi0)))
(let ((?x340 (+ 0.0 ?x339)))
(let ((?x342 (+ ?x340 (/ 18028.0 78125.0))))
(let (($x229 (> (* 1.0 (- ?x342 ?x157)) ?x231)))
(let (($x266 (or $x229)))
(and $x266))))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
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
 (let ((?x231 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x339 (* (/ 1.0 2.0) xi0)))
(let ((?x340 (+ 0.0 ?x339)))
(let ((?x342 (+ ?x340 (/ 18028.0 78125.0))))
(let (($x84 (> (- (* 1.0 (- ?x342 ?x157))) ?x231)))
(let (($x240 (or $x84)))
(and $x240))))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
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
 (let ((?x231 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x343 (* (/ 1.0 4.0) xi1)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x346 (+ ?x344 (/ 39051.0 156250.0))))
(let (($x266 (> (* 1.0 (- ?x346 ?x158)) ?x231)))
(let (($x299 (or $x266)))
(and $x299))))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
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
 (let ((?x231 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x343 (* (/ 1.0 4.0) xi1)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x346 (+ ?x344 (/ 39051.0 156250.0))))
(let (($x84 (> (- (* 1.0 (- ?x346 ?x158))) ?x231)))
(let (($x291 (or $x84)))
(and $x291))))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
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
 (let ((?x231 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x162 (to_real s0_e1_k0)))
(let ((?x216 (* (/ 1.0 10.0) ?x162)))
(let ((?x339 (* (/ 1.0 2.0) xi0)))
(let ((?x340 (+ 0.0 ?x339)))
(let ((?x342 (+ ?x340 (/ 18028.0 78125.0))))
(let (($x266 (> (* 1.0 (- ?x342 ?x216)) ?x231)))
(let (($x299 (or $x266)))
(and $x299))))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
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
 (let ((?x231 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x162 (to_real s0_e1_k0)))
(let ((?x216 (* (/ 1.0 10.0) ?x162)))
(let ((?x339 (* (/ 1.0 2.0) xi0)))
(let ((?x340 (+ 0.0 ?x339)))
(let ((?x342 (+ ?x340 (/ 18028.0 78125.0))))
(let (($x69 (> (- (* 1.0 (- ?x342 ?x216))) ?x231)))
(let (($x229 (or $x69)))
(and $x229))))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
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
 (let ((?x231 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x189 (to_real s0_e1_k1)))
(let ((?x217 (* (/ 1.0 10.0) ?x189)))
(let ((?x343 (* (/ 1.0 4.0) xi1)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x346 (+ ?x344 (/ 39051.0 156250.0))))
(let (($x299 (> (* 1.0 (- ?x346 ?x217)) ?x231)))
(let (($x318 (or $x299)))
(and $x318))))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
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
 (let ((?x231 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x189 (to_real s0_e1_k1)))
(let ((?x217 (* (/ 1.0 10.0) ?x189)))
(let ((?x343 (* (/ 1.0 4.0) xi1)))
(let ((?x344 (+ 0.0 ?x343)))
(let ((?x346 (+ ?x344 (/ 39051.0 156250.0))))
(let (($x69 (> (- (* 1.0 (- ?x346 ?x217))) ?x231)))
(let (($x83 (or $x69)))
(and $x83))))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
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
 (let ((?x231 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x232 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e2_k0))))))
(let (($x299 (> ?x232 ?x231)))
(let (($x318 (or $x299)))
(and $x318))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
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
 (let ((?x231 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x232 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e2_k0))))))
(let (($x70 (> (- ?x232) ?x231)))
(let (($x106 (or $x70)))
(and $x106))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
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
 (let ((?x231 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x299 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e2_k1))))))
(let (($x318 (> ?x299 ?x231)))
(let (($x200 (or $x318)))
(and $x200))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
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
 (let ((?x231 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x299 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e2_k1))))))
(let (($x106 (> (- ?x299) ?x231)))
(let (($x146 (or $x106)))
(and $x146))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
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
 (let ((?x231 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x266 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e3_k0))))))
(let (($x318 (> ?x266 ?x231)))
(let (($x200 (or $x318)))
(and $x200))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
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
 (let ((?x231 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x266 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e3_k0))))))
(let (($x268 (> (- ?x266) ?x231)))
(let (($x70 (or $x268)))
(and $x70))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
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
 (let ((?x231 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x318 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e3_k1))))))
(let (($x200 (> ?x318 ?x231)))
(let (($x114 (or $x200)))
(and $x114))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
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
 (let ((?x231 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x318 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e3_k1))))))
(let (($x70 (> (- ?x318) ?x231)))
(let (($x106 (or $x70)))
(and $x106))))))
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
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
(let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x76 (and $x159 $x220)))
(let (($x106 (not $x76)))
(and $x106))))))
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
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x220))))
(assert
 (let ((?x105 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x221 (* (/ 1.0 2.0) xi0)))
(let ((?x222 (+ 0.0 ?x221)))
(let ((?x224 (+ ?x222 (/ 9014.0 78125.0))))
(let (($x179 (> (* 1.0 (- ?x224 ?x157)) ?x105)))
(let (($x180 (or $x179)))
(and $x180))))))))))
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
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x220))))
(assert
 (let ((?x105 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x221 (* (/ 1.0 2.0) xi0)))
(let ((?x222 (+ 0.0 ?x221)))
(let ((?x224 (+ ?x222 (/ 9014.0 78125.0))))
(let (($x102 (> (- (* 1.0 (- ?x224 ?x157))) ?x105)))
(let (($x63 (or $x102)))
(and $x63))))))))))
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
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x220))))
(assert
 (let ((?x105 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x225 (* (/ 1.0 4.0) xi1)))
(let ((?x226 (+ 0.0 ?x225)))
(let ((?x228 (+ ?x226 (/ 39051.0 312500.0))))
(let (($x208 (> (* 1.0 (- ?x228 ?x158)) ?x105)))
(let (($x145 (or $x208)))
(and $x145))))))))))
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
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x220))))
(assert
 (let ((?x105 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x225 (* (/ 1.0 4.0) xi1)))
(let ((?x226 (+ 0.0 ?x225)))
(let ((?x228 (+ ?x226 (/ 39051.0 312500.0))))
(let (($x135 (> (- (* 1.0 (- ?x228 ?x158))) ?x105)))
(let (($x198 (or $x135)))
(and $x198))))))))))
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
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x220))))
(assert
 (let ((?x105 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x74 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e1_k0))))))
(let (($x59 (> ?x74 ?x105)))
(let (($x209 (or $x59)))
(and $x209))))))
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
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x220))))
(assert
 (let ((?x105 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x74 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e1_k0))))))
(let (($x207 (> (- ?x74) ?x105)))
(let (($x146 (or $x207)))
(and $x146))))))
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
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x220))))
(assert
 (let ((?x105 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x170 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e1_k1))))))
(let (($x68 (> ?x170 ?x105)))
(let (($x173 (or $x68)))
(and $x173))))))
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
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x220))))
(assert
 (let ((?x105 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x170 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e1_k1))))))
(let (($x63 (> (- ?x170) ?x105)))
(let (($x174 (or $x63)))
(and $x174))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
(let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x200 (and $x159 $x220)))
(let (($x105 (not $x200)))
(and $x105))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x220))))
(assert
 (let ((?x104 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x221 (* (/ 1.0 2.0) xi0)))
(let ((?x222 (+ 0.0 ?x221)))
(let ((?x224 (+ ?x222 (/ 18028.0 78125.0))))
(let (($x180 (> (* 1.0 (- ?x224 ?x157)) ?x104)))
(let (($x201 (or $x180)))
(and $x201))))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x220))))
(assert
 (let ((?x104 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x221 (* (/ 1.0 2.0) xi0)))
(let ((?x222 (+ 0.0 ?x221)))
(let ((?x224 (+ ?x222 (/ 18028.0 78125.0))))
(let (($x174 (> (- (* 1.0 (- ?x224 ?x157))) ?x104)))
(let (($x69 (or $x174)))
(and $x69))))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x220))))
(assert
 (let ((?x104 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x225 (* (/ 1.0 4.0) xi1)))
(let ((?x226 (+ 0.0 ?x225)))
(let ((?x228 (+ ?x226 (/ 39051.0 156250.0))))
(let (($x202 (> (* 1.0 (- ?x228 ?x158)) ?x104)))
(let (($x145 (or $x202)))
(and $x145))))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x220))))
(assert
 (let ((?x104 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x225 (* (/ 1.0 4.0) xi1)))
(let ((?x226 (+ 0.0 ?x225)))
(let ((?x228 (+ ?x226 (/ 39051.0 156250.0))))
(let (($x179 (> (- (* 1.0 (- ?x228 ?x158))) ?x104)))
(let (($x68 (or $x179)))
(and $x68))))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x220))))
(assert
 (let ((?x104 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x106 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e1_k0))))))
(let (($x74 (> ?x106 ?x104)))
(let (($x173 (or $x74)))
(and $x173))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x220))))
(assert
 (let ((?x104 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x106 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e1_k0))))))
(let (($x170 (> (- ?x106) ?x104)))
(let (($x146 (or $x170)))
(and $x146))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x220))))
(assert
 (let ((?x104 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x114 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e1_k1))))))
(let (($x69 (> ?x114 ?x104)))
(let (($x172 (or $x69)))
(and $x172))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e1_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e1_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x220))))
(assert
 (let ((?x104 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x114 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e1_k1))))))
(let (($x81 (> (- ?x114) ?x104)))
(let (($x209 (or $x81)))
(and $x209))))))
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
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
(let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x76 (and $x159 $x218)))
(let (($x105 (not $x76)))
(and $x105))))))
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
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x104 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x222 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let (($x205 (> (* 1.0 (- ?x222 ?x157)) ?x104)))
(let (($x206 (or $x205)))
(and $x206))))))))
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
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x104 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x222 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let (($x179 (> (- (* 1.0 (- ?x222 ?x157))) ?x104)))
(let (($x81 (or $x179)))
(and $x81))))))))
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
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x104 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x226 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let (($x180 (> (* 1.0 (- ?x226 ?x158)) ?x104)))
(let (($x147 (or $x180)))
(and $x147))))))))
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
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x104 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x226 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let (($x135 (> (- (* 1.0 (- ?x226 ?x158))) ?x104)))
(let (($x105 (or $x135)))
(and $x105))))))))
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
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x104 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x162 (to_real s0_e1_k0)))
(let ((?x216 (* (/ 1.0 10.0) ?x162)))
(let ((?x222 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let (($x172 (> (* 1.0 (- ?x222 ?x216)) ?x104)))
(let (($x179 (or $x172)))
(and $x179))))))))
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
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x104 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x162 (to_real s0_e1_k0)))
(let ((?x216 (* (/ 1.0 10.0) ?x162)))
(let ((?x222 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let (($x60 (> (- (* 1.0 (- ?x222 ?x216))) ?x104)))
(let (($x206 (or $x60)))
(and $x206))))))))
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
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x104 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x189 (to_real s0_e1_k1)))
(let ((?x217 (* (/ 1.0 10.0) ?x189)))
(let ((?x226 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let (($x135 (> (* 1.0 (- ?x226 ?x217)) ?x104)))
(let (($x173 (or $x135)))
(and $x173))))))))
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
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x104 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x189 (to_real s0_e1_k1)))
(let ((?x217 (* (/ 1.0 10.0) ?x189)))
(let ((?x226 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let (($x70 (> (- (* 1.0 (- ?x226 ?x217))) ?x104)))
(let (($x199 (or $x70)))
(and $x199))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
(let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x103 (and $x159 $x218)))
(let (($x63 (not $x103)))
(and $x63))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x62 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x222 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let (($x104 (> (* 1.0 (- ?x222 ?x157)) ?x62)))
(let (($x199 (or $x104)))
(and $x199))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x62 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x222 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let (($x114 (> (- (* 1.0 (- ?x222 ?x157))) ?x62)))
(let (($x65 (or $x114)))
(and $x65))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x62 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x226 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let (($x179 (> (* 1.0 (- ?x226 ?x158)) ?x62)))
(let (($x145 (or $x179)))
(and $x145))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x62 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x226 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let (($x74 (> (- (* 1.0 (- ?x226 ?x158))) ?x62)))
(let (($x169 (or $x74)))
(and $x169))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x62 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x162 (to_real s0_e1_k0)))
(let ((?x216 (* (/ 1.0 10.0) ?x162)))
(let ((?x222 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let (($x68 (> (* 1.0 (- ?x222 ?x216)) ?x62)))
(let (($x70 (or $x68)))
(and $x70))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x62 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x162 (to_real s0_e1_k0)))
(let ((?x216 (* (/ 1.0 10.0) ?x162)))
(let ((?x222 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let (($x113 (> (- (* 1.0 (- ?x222 ?x216))) ?x62)))
(let (($x205 (or $x113)))
(and $x205))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x62 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x189 (to_real s0_e1_k1)))
(let ((?x217 (* (/ 1.0 10.0) ?x189)))
(let ((?x226 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let (($x206 (> (* 1.0 (- ?x226 ?x217)) ?x62)))
(let (($x196 (or $x206)))
(and $x196))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x162 (to_real s0_e1_k0)))
 (let ((?x163 (- ?x162 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x163 ?x92) (< ?x92 (+ ?x162 (/ 1.0 2.0)))) (= ?x92 ?x163))))))))
(assert
 (let ((?x189 (to_real s0_e1_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x190 ?x127) (< ?x127 (+ ?x189 (/ 1.0 2.0)))) (= ?x127 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x218))))
(assert
 (let ((?x62 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x189 (to_real s0_e1_k1)))
(let ((?x217 (* (/ 1.0 10.0) ?x189)))
(let ((?x226 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let (($x81 (> (- (* 1.0 (- ?x226 ?x217))) ?x62)))
(let (($x75 (or $x81)))
(and $x75))))))))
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
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x113 (and $x159)))
(let (($x138 (not $x113)))
(and $x138)))))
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
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x137 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x163 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let (($x135 (> (* 1.0 (- ?x163 ?x157)) ?x137)))
(let (($x63 (or $x135)))
(and $x63))))))))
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
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x137 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x163 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let (($x105 (> (- (* 1.0 (- ?x163 ?x157))) ?x137)))
(let (($x65 (or $x105)))
(and $x65))))))))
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
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x137 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x167 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let (($x175 (> (* 1.0 (- ?x167 ?x158)) ?x137)))
(let (($x138 (or $x175)))
(and $x138))))))))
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
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x137 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x167 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let (($x172 (> (- (* 1.0 (- ?x167 ?x158))) ?x137)))
(let (($x169 (or $x172)))
(and $x169))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x61 (and $x159)))
(let (($x63 (not $x61)))
(and $x63)))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x62 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x163 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let (($x106 (> (* 1.0 (- ?x163 ?x157)) ?x62)))
(let (($x70 (or $x106)))
(and $x70))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x62 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x163 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let (($x104 (> (- (* 1.0 (- ?x163 ?x157))) ?x62)))
(let (($x65 (or $x104)))
(and $x65))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x62 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x167 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let (($x175 (> (* 1.0 (- ?x167 ?x158)) ?x62)))
(let (($x63 (or $x175)))
(and $x63))))))))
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
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 15625.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x62 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x167 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let (($x139 (> (- (* 1.0 (- ?x167 ?x158))) ?x62)))
(let (($x68 (or $x139)))
(and $x68))))))))
(check-sat)

