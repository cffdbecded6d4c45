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
 (let ((?x121 (/ 1.0 200.0)))
 (>= eps ?x121)))
(assert
 (let ((?x118 (+ (* 1.0 eps) 0.0)))
 (let (($x137 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x118)))
 (let ((?x124 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x107 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x118)))
 (let ((?x83 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x83 ?x118) $x107) (and (<= ?x124 ?x118) $x137))))))))
(assert
 (let ((?x51 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x87 (- ?x62 ?x51)))
 (let ((?x92 (+ (* ?x51 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 7.0)))
 (or (and (< ?x87 ?x92) (< ?x92 (+ ?x62 ?x51))) (= ?x92 ?x87)))))))
(assert
 (let ((?x51 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x78 (- ?x77 ?x51)))
 (let ((?x85 (+ (* (/ 2.0 5.0) (to_real c_k1)) (/ 7.0 2.0))))
 (or (and (< ?x78 ?x85) (< ?x85 (+ ?x77 ?x51))) (= ?x85 ?x78)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x58 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x73 (+ ?x58 0.0)))
(let ((?x102 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 7.0 200.0)))))
(let ((?x80 (* 1.0 ?x102)))
(let ((?x93 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 7.0 100.0))))
(let ((?x61 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x93))))
(let (($x111 (and (and (<= ?x61 ?x73) (<= (- ?x61) ?x73)) (and (<= ?x80 ?x73) (<= (- ?x80) ?x73)))))
(let (($x89 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x89) (not $x111)))))))))))
(check-sat)
