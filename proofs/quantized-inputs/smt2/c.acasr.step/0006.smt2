; relcheck query c.acasr.step:run:u6:all
; expected status: unsat
; mode run, abstract input ['3/50'], piece all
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
 (let ((?x13 (/ 1.0 200.0)))
 (>= eps ?x13)))
(assert
 (let ((?x64 (+ (* 1.0 eps) 0.0)))
 (let (($x50 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x64)))
 (let ((?x24 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x66 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x64)))
 (let ((?x15 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x15 ?x64) $x66) (and (<= ?x24 ?x64) $x50))))))))
(assert
 (let ((?x54 (/ 1.0 2.0)))
 (let ((?x43 (to_real s_e0_k0)))
 (let ((?x55 (- ?x43 ?x54)))
 (let ((?x44 (+ (* ?x54 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 6.0)))
 (or (and (< ?x55 ?x44) (< ?x44 (+ ?x43 ?x54))) (= ?x44 ?x55)))))))
(assert
 (let ((?x54 (/ 1.0 2.0)))
 (let ((?x32 (to_real s_e0_k1)))
 (let ((?x59 (- ?x32 ?x54)))
 (let ((?x37 (+ (* (/ 2.0 5.0) (to_real c_k1)) 3.0)))
 (or (and (< ?x59 ?x37) (< ?x37 (+ ?x32 ?x54))) (= ?x37 ?x59)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x158 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x98 (+ ?x158 0.0)))
(let ((?x180 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 3.0 100.0)))))
(let ((?x132 (* 1.0 ?x180)))
(let ((?x86 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 3.0 50.0))))
(let ((?x85 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x86))))
(let (($x191 (and (and (<= ?x85 ?x98) (<= (- ?x85) ?x98)) (and (<= ?x132 ?x98) (<= (- ?x132) ?x98)))))
(let (($x72 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x72) (not $x191)))))))))))
(check-sat)
