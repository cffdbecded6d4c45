; relcheck query c.acasr.step:run:u7:all
; expected status: unsat
; mode run, abstract input ['7/100'], piece all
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
 (let ((?x71 (/ 1.0 200.0)))
 (>= eps ?x71)))
(assert
 (let ((?x42 (+ (* 1.0 eps) 0.0)))
 (let (($x58 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x42)))
 (let ((?x23 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x40 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x42)))
 (let ((?x36 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x36 ?x42) $x40) (and (<= ?x23 ?x42) $x58))))))))
(assert
 (let ((?x27 (/ 1.0 2.0)))
 (let ((?x26 (to_real s_e0_k0)))
 (let ((?x30 (- ?x26 ?x27)))
 (let ((?x25 (+ (* ?x27 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 7.0)))
 (or (and (< ?x30 ?x25) (< ?x25 (+ ?x26 ?x27))) (= ?x25 ?x30)))))))
(assert
 (let ((?x27 (/ 1.0 2.0)))
 (let ((?x66 (to_real s_e0_k1)))
 (let ((?x33 (- ?x66 ?x27)))
 (let ((?x52 (+ (* (/ 2.0 5.0) (to_real c_k1)) (/ 7.0 2.0))))
 (or (and (< ?x33 ?x52) (< ?x52 (+ ?x66 ?x27))) (= ?x52 ?x33)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x193 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x139 (+ ?x193 0.0)))
(let ((?x239 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 7.0 200.0)))))
(let ((?x121 (* 1.0 ?x239)))
(let ((?x144 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 7.0 100.0))))
(let ((?x131 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x144))))
(let (($x135 (and (and (<= ?x131 ?x139) (<= (- ?x131) ?x139)) (and (<= ?x121 ?x139) (<= (- ?x121) ?x139)))))
(let (($x140 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x140) (not $x135)))))))))))
(check-sat)
