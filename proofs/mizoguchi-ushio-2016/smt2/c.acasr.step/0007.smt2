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
 (let ((?x74 (/ 1.0 200.0)))
 (>= eps ?x74)))
(assert
 (let ((?x36 (+ (* 1.0 eps) 0.0)))
 (let (($x79 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x36)))
 (let ((?x56 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x58 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x36)))
 (let ((?x59 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x59 ?x36) $x58) (and (<= ?x56 ?x36) $x79))))))))
(assert
 (let ((?x43 (/ 1.0 2.0)))
 (let ((?x42 (to_real s_e0_k0)))
 (let ((?x44 (- ?x42 ?x43)))
 (let ((?x18 (+ (* ?x43 (to_real c_k0)) (/ 72112.0 3125.0))))
 (or (and (< ?x44 ?x18) (< ?x18 (+ ?x42 ?x43))) (= ?x18 ?x44)))))))
(assert
 (let ((?x43 (/ 1.0 2.0)))
 (let ((?x19 (to_real s_e0_k1)))
 (let ((?x23 (- ?x19 ?x43)))
 (let ((?x15 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 78102.0 3125.0))))
 (or (and (< ?x23 ?x15) (< ?x15 (+ ?x19 ?x43))) (= ?x15 ?x23)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40))))
(assert
 (let ((?x217 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps)))))
(let ((?x102 (+ ?x217 0.0)))
(let ((?x86 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 156250.0)))))
(let ((?x224 (* 1.0 ?x86)))
(let ((?x230 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) (+ (* (/ 1.0 2.0) xi0) (/ 18028.0 78125.0)))))
(let ((?x201 (* 1.0 ?x230)))
(let (($x132 (and (and (<= ?x201 ?x102) (<= (- ?x201) ?x102)) (and (<= ?x224 ?x102) (<= (- ?x224) ?x102)))))
(let (($x29 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
(or (not $x29) (not $x132)))))))))))
(check-sat)
