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
 (let ((?x161 (/ 1.0 200.0)))
 (>= eps ?x161)))
(assert
 (let ((?x109 (+ (* 1.0 eps) 0.0)))
 (let (($x237 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x109)))
 (let ((?x65 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x110 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x109)))
 (let ((?x51 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x51 ?x109) $x110) (and (<= ?x65 ?x109) $x237))))))))
(assert
 (let ((?x88 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x60 (- ?x62 ?x88)))
 (let ((?x197 (+ (* ?x88 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 7.0)))
 (or (and (< ?x60 ?x197) (< ?x197 (+ ?x62 ?x88))) (= ?x197 ?x60)))))))
(assert
 (let ((?x88 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x176 (- ?x77 ?x88)))
 (let ((?x220 (+ (* (/ 2.0 5.0) (to_real c_k1)) (/ 7.0 2.0))))
 (or (and (< ?x176 ?x220) (< ?x220 (+ ?x77 ?x88))) (= ?x220 ?x176)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x167 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x123 (+ ?x167 0.0)))
(let ((?x119 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 7.0 200.0)))))
(let ((?x47 (* 1.0 ?x119)))
(let ((?x146 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 7.0 100.0))))
(let ((?x166 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x146))))
(let (($x68 (and (and (<= ?x166 ?x123) (<= (- ?x166) ?x123)) (and (<= ?x47 ?x123) (<= (- ?x47) ?x123)))))
(let (($x103 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x103) (not $x68)))))))))))
(check-sat)
