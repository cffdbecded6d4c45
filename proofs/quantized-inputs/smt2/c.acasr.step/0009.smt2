; relcheck query c.acasr.step:run:u9:all
; expected status: unsat
; mode run, abstract input ['9/100'], piece all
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
 (let ((?x56 (/ 1.0 200.0)))
 (>= eps ?x56)))
(assert
 (let ((?x94 (+ (* 1.0 eps) 0.0)))
 (let (($x165 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x94)))
 (let ((?x110 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x38 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x94)))
 (let ((?x167 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x167 ?x94) $x38) (and (<= ?x110 ?x94) $x165))))))))
(assert
 (let ((?x142 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x73 (- ?x62 ?x142)))
 (let ((?x118 (+ (* ?x142 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 9.0)))
 (or (and (< ?x73 ?x118) (< ?x118 (+ ?x62 ?x142))) (= ?x118 ?x73)))))))
(assert
 (let ((?x142 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x236 (- ?x77 ?x142)))
 (let ((?x113 (+ (* (/ 2.0 5.0) (to_real c_k1)) (/ 9.0 2.0))))
 (or (and (< ?x236 ?x113) (< ?x113 (+ ?x77 ?x142))) (= ?x113 ?x236)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x103 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x102 (+ ?x103 0.0)))
(let ((?x174 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 9.0 200.0)))))
(let ((?x65 (* 1.0 ?x174)))
(let ((?x162 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 9.0 100.0))))
(let ((?x95 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x162))))
(let (($x197 (and (and (<= ?x95 ?x102) (<= (- ?x95) ?x102)) (and (<= ?x65 ?x102) (<= (- ?x65) ?x102)))))
(let (($x123 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x123) (not $x197)))))))))))
(check-sat)
