; relcheck query c.acasr.step:run:u2:all
; expected status: unsat
; mode run, abstract input ['1/50'], piece all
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
 (let ((?x39 (+ (* 1.0 eps) 0.0)))
 (let (($x23 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x39)))
 (let ((?x60 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x42 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x39)))
 (let ((?x37 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x37 ?x39) $x42) (and (<= ?x60 ?x39) $x23))))))))
(assert
 (let ((?x28 (/ 1.0 2.0)))
 (let ((?x27 (to_real s_e0_k0)))
 (let ((?x30 (- ?x27 ?x28)))
 (let ((?x46 (+ (* ?x28 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 2.0)))
 (or (and (< ?x30 ?x46) (< ?x46 (+ ?x27 ?x28))) (= ?x46 ?x30)))))))
(assert
 (let ((?x28 (/ 1.0 2.0)))
 (let ((?x67 (to_real s_e0_k1)))
 (let ((?x68 (- ?x67 ?x28)))
 (let ((?x24 (+ (* (/ 2.0 5.0) (to_real c_k1)) 1.0)))
 (or (and (< ?x68 ?x24) (< ?x24 (+ ?x67 ?x28))) (= ?x24 ?x68)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x127 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x126 (+ ?x127 0.0)))
(let ((?x191 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 100.0)))))
(let ((?x104 (* 1.0 ?x191)))
(let ((?x198 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 1.0 50.0))))
(let ((?x109 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x198))))
(let (($x158 (and (and (<= ?x109 ?x126) (<= (- ?x109) ?x126)) (and (<= ?x104 ?x126) (<= (- ?x104) ?x126)))))
(let (($x70 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x70) (not $x158)))))))))))
(check-sat)
