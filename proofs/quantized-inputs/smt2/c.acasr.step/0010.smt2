; relcheck query c.acasr.step:run:u10:all
; expected status: unsat
; mode run, abstract input ['1/10'], piece all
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
 (let ((?x165 (/ 1.0 200.0)))
 (>= eps ?x165)))
(assert
 (let ((?x59 (+ (* 1.0 eps) 0.0)))
 (let (($x38 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x59)))
 (let ((?x37 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x22 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x59)))
 (let ((?x26 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x26 ?x59) $x22) (and (<= ?x37 ?x59) $x38))))))))
(assert
 (let ((?x19 (/ 1.0 2.0)))
 (let ((?x69 (to_real s_e0_k0)))
 (let ((?x24 (- ?x69 ?x19)))
 (let ((?x39 (+ (* ?x19 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 10.0)))
 (or (and (< ?x24 ?x39) (< ?x39 (+ ?x69 ?x19))) (= ?x39 ?x24)))))))
(assert
 (let ((?x19 (/ 1.0 2.0)))
 (let ((?x57 (to_real s_e0_k1)))
 (let ((?x60 (- ?x57 ?x19)))
 (let ((?x62 (+ (* (/ 2.0 5.0) (to_real c_k1)) 5.0)))
 (or (and (< ?x60 ?x62) (< ?x62 (+ ?x57 ?x19))) (= ?x62 ?x60)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x114 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x181 (+ ?x114 0.0)))
(let ((?x201 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 20.0)))))
(let ((?x174 (* 1.0 ?x201)))
(let ((?x48 (/ 1.0 10.0)))
(let ((?x98 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) (+ (+ (* (/ 1.0 2.0) xi0) (* ?x48 xi1)) ?x48))))
(let ((?x86 (* 1.0 ?x98)))
(let (($x144 (and (and (<= ?x86 ?x181) (<= (- ?x86) ?x181)) (and (<= ?x174 ?x181) (<= (- ?x174) ?x181)))))
(let (($x71 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x71) (not $x144))))))))))))
(check-sat)
