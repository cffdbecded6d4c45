; relcheck query c.acasr.step:run:u8:all
; expected status: unsat
; mode run, abstract input ['2/25'], piece all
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
 (let ((?x210 (/ 1.0 200.0)))
 (>= eps ?x210)))
(assert
 (let ((?x52 (+ (* 1.0 eps) 0.0)))
 (let (($x31 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x52)))
 (let ((?x30 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x41 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x52)))
 (let ((?x19 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x19 ?x52) $x41) (and (<= ?x30 ?x52) $x31))))))))
(assert
 (let ((?x15 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x35 (- ?x62 ?x15)))
 (let ((?x54 (+ (* ?x15 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 8.0)))
 (or (and (< ?x35 ?x54) (< ?x54 (+ ?x62 ?x15))) (= ?x54 ?x35)))))))
(assert
 (let ((?x15 (/ 1.0 2.0)))
 (let ((?x39 (to_real s_e0_k1)))
 (let ((?x40 (- ?x39 ?x15)))
 (let ((?x55 (+ (* (/ 2.0 5.0) (to_real c_k1)) 4.0)))
 (or (and (< ?x40 ?x55) (< ?x55 (+ ?x39 ?x15))) (= ?x55 ?x40)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x125 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x209 (+ ?x125 0.0)))
(let ((?x86 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 25.0)))))
(let ((?x92 (* 1.0 ?x86)))
(let ((?x190 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 2.0 25.0))))
(let ((?x168 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x190))))
(let (($x217 (and (and (<= ?x168 ?x209) (<= (- ?x168) ?x209)) (and (<= ?x92 ?x209) (<= (- ?x92) ?x209)))))
(let (($x76 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x76) (not $x217)))))))))))
(check-sat)
