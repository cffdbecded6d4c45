; relcheck query c.acasr.step:run:u4:all
; expected status: unsat
; mode run, abstract input ['1/25'], piece all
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
 (let ((?x174 (/ 1.0 200.0)))
 (>= eps ?x174)))
(assert
 (let ((?x132 (+ (* 1.0 eps) 0.0)))
 (let (($x100 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x132)))
 (let ((?x83 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x111 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x132)))
 (let ((?x103 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x103 ?x132) $x111) (and (<= ?x83 ?x132) $x100))))))))
(assert
 (let ((?x97 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x69 (- ?x62 ?x97)))
 (let ((?x85 (+ (* ?x97 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 4.0)))
 (or (and (< ?x69 ?x85) (< ?x85 (+ ?x62 ?x97))) (= ?x85 ?x69)))))))
(assert
 (let ((?x97 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x75 (- ?x77 ?x97)))
 (let ((?x54 (+ (* (/ 2.0 5.0) (to_real c_k1)) 2.0)))
 (or (and (< ?x75 ?x54) (< ?x54 (+ ?x77 ?x97))) (= ?x54 ?x75)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x45 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x102 (+ ?x45 0.0)))
(let ((?x66 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 50.0)))))
(let ((?x38 (* 1.0 ?x66)))
(let ((?x123 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 1.0 25.0))))
(let ((?x153 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x123))))
(let (($x121 (and (and (<= ?x153 ?x102) (<= (- ?x153) ?x102)) (and (<= ?x38 ?x102) (<= (- ?x38) ?x102)))))
(let (($x147 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x147) (not $x121)))))))))))
(check-sat)
