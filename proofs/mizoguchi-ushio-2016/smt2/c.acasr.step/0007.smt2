; relcheck query c.acasr.step:11:u1:all
; expected status: unsat
; mode 11, abstract input ['8/125'], piece all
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
 (let ((?x147 (/ 1.0 200.0)))
 (>= eps ?x147)))
(assert
 (let ((?x246 (+ (* 1.0 eps) 0.0)))
 (let (($x126 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x246)))
 (let ((?x73 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x98 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x246)))
 (let ((?x179 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x179 ?x246) $x98) (and (<= ?x73 ?x246) $x126))))))))
(assert
 (let ((?x209 (/ 1.0 2.0)))
 (let ((?x64 (to_real s_e0_k0)))
 (let ((?x155 (- ?x64 ?x209)))
 (let ((?x146 (+ (* ?x209 (to_real c_k0)) (/ 72112.0 3125.0))))
 (or (and (< ?x155 ?x146) (< ?x146 (+ ?x64 ?x209))) (= ?x146 ?x155)))))))
(assert
 (let ((?x209 (/ 1.0 2.0)))
 (let ((?x79 (to_real s_e0_k1)))
 (let ((?x264 (- ?x79 ?x209)))
 (let ((?x299 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 78102.0 3125.0))))
 (or (and (< ?x264 ?x299) (< ?x299 (+ ?x79 ?x209))) (= ?x299 ?x264)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40))))
(assert
 (let ((?x106 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps)))))
(let ((?x171 (+ ?x106 0.0)))
(let ((?x41 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 156250.0)))))
(let ((?x85 (* 1.0 ?x41)))
(let ((?x234 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) (+ (* (/ 1.0 2.0) xi0) (/ 18028.0 78125.0)))))
(let ((?x300 (* 1.0 ?x234)))
(let (($x49 (and (and (<= ?x300 ?x171) (<= (- ?x300) ?x171)) (and (<= ?x85 ?x171) (<= (- ?x85) ?x171)))))
(let (($x273 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
(or (not $x273) (not $x49)))))))))))
(check-sat)
