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
 (let ((?x100 (/ 1.0 200.0)))
 (>= eps ?x100)))
(assert
 (let ((?x39 (+ (* 1.0 eps) 0.0)))
 (let (($x107 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x39)))
 (let ((?x83 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x46 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x39)))
 (let ((?x58 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x58 ?x39) $x46) (and (<= ?x83 ?x39) $x107))))))))
(assert
 (let ((?x157 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x37 (- ?x62 ?x157)))
 (let ((?x143 (+ (* ?x157 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 9.0)))
 (or (and (< ?x37 ?x143) (< ?x143 (+ ?x62 ?x157))) (= ?x143 ?x37)))))))
(assert
 (let ((?x157 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x137 (- ?x77 ?x157)))
 (let ((?x42 (+ (* (/ 2.0 5.0) (to_real c_k1)) (/ 9.0 2.0))))
 (or (and (< ?x137 ?x42) (< ?x42 (+ ?x77 ?x157))) (= ?x42 ?x137)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x65 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x89 (+ ?x65 0.0)))
(let ((?x98 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 9.0 200.0)))))
(let ((?x193 (* 1.0 ?x98)))
(let ((?x92 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 9.0 100.0))))
(let ((?x93 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x92))))
(let (($x156 (and (and (<= ?x93 ?x89) (<= (- ?x93) ?x89)) (and (<= ?x193 ?x89) (<= (- ?x193) ?x89)))))
(let (($x73 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x73) (not $x156)))))))))))
(check-sat)
