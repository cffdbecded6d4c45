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
 (let ((?x46 (/ 1.0 200.0)))
 (>= eps ?x46)))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x35 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x131)))
 (let ((?x92 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x44 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x131)))
 (let ((?x142 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x142 ?x131) $x44) (and (<= ?x92 ?x131) $x35))))))))
(assert
 (let ((?x103 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x102 (- ?x62 ?x103)))
 (let ((?x133 (+ (* ?x103 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 10.0)))
 (or (and (< ?x102 ?x133) (< ?x133 (+ ?x62 ?x103))) (= ?x133 ?x102)))))))
(assert
 (let ((?x103 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x65 (- ?x77 ?x103)))
 (let ((?x164 (+ (* (/ 2.0 5.0) (to_real c_k1)) 5.0)))
 (or (and (< ?x65 ?x164) (< ?x164 (+ ?x77 ?x103))) (= ?x164 ?x65)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x80 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x171 (+ ?x80 0.0)))
(let ((?x61 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 20.0)))))
(let ((?x110 (* 1.0 ?x61)))
(let ((?x60 (/ 1.0 10.0)))
(let ((?x220 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) (+ (+ (* (/ 1.0 2.0) xi0) (* ?x60 xi1)) ?x60))))
(let ((?x168 (* 1.0 ?x220)))
(let (($x130 (and (and (<= ?x168 ?x171) (<= (- ?x168) ?x171)) (and (<= ?x110 ?x171) (<= (- ?x110) ?x171)))))
(let (($x126 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x126) (not $x130))))))))))))
(check-sat)
