; relcheck query c.acasr.step:run:u5:all
; expected status: unsat
; mode run, abstract input ['1/20'], piece all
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
 (let ((?x107 (/ 1.0 200.0)))
 (>= eps ?x107)))
(assert
 (let ((?x165 (+ (* 1.0 eps) 0.0)))
 (let (($x61 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x165)))
 (let ((?x40 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x110 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x165)))
 (let ((?x55 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x55 ?x165) $x110) (and (<= ?x40 ?x165) $x61))))))))
(assert
 (let ((?x52 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x39 (- ?x62 ?x52)))
 (let ((?x172 (+ (* ?x52 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 5.0)))
 (or (and (< ?x39 ?x172) (< ?x172 (+ ?x62 ?x52))) (= ?x172 ?x39)))))))
(assert
 (let ((?x52 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x144 (- ?x77 ?x52)))
 (let ((?x76 (+ (* (/ 2.0 5.0) (to_real c_k1)) (/ 5.0 2.0))))
 (or (and (< ?x144 ?x76) (< ?x76 (+ ?x77 ?x52))) (= ?x76 ?x144)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x103 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x128 (+ ?x103 0.0)))
(let ((?x92 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 40.0)))))
(let ((?x36 (* 1.0 ?x92)))
(let ((?x139 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 1.0 20.0))))
(let ((?x104 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x139))))
(let (($x114 (and (and (<= ?x104 ?x128) (<= (- ?x104) ?x128)) (and (<= ?x36 ?x128) (<= (- ?x36) ?x128)))))
(let (($x94 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x94) (not $x114)))))))))))
(check-sat)
