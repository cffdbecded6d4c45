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
 (let ((?x145 (/ 1.0 200.0)))
 (>= eps ?x145)))
(assert
 (let ((?x95 (+ (* 1.0 eps) 0.0)))
 (let (($x48 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x95)))
 (let ((?x104 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x167 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x95)))
 (let ((?x52 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x52 ?x95) $x167) (and (<= ?x104 ?x95) $x48))))))))
(assert
 (let ((?x51 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x103 (- ?x62 ?x51)))
 (let ((?x42 (+ (* ?x51 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 6.0)))
 (or (and (< ?x103 ?x42) (< ?x42 (+ ?x62 ?x51))) (= ?x42 ?x103)))))))
(assert
 (let ((?x51 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x92 (- ?x77 ?x51)))
 (let ((?x170 (+ (* (/ 2.0 5.0) (to_real c_k1)) 3.0)))
 (or (and (< ?x92 ?x170) (< ?x170 (+ ?x77 ?x51))) (= ?x170 ?x92)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x60 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x178 (+ ?x60 0.0)))
(let ((?x40 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 3.0 100.0)))))
(let ((?x176 (* 1.0 ?x40)))
(let ((?x61 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 3.0 50.0))))
(let ((?x65 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x61))))
(let (($x93 (and (and (<= ?x65 ?x178) (<= (- ?x65) ?x178)) (and (<= ?x176 ?x178) (<= (- ?x176) ?x178)))))
(let (($x216 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x216) (not $x93)))))))))))
(check-sat)
