; relcheck query c.acasr.step:run:u0:all
; expected status: unsat
; mode run, abstract input ['0'], piece all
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
 (let ((?x20 (/ 1.0 200.0)))
 (>= eps ?x20)))
(assert
 (let ((?x30 (+ (* 1.0 eps) 0.0)))
 (let (($x41 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x30)))
 (let ((?x38 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x33 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x30)))
 (let ((?x27 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x27 ?x30) $x33) (and (<= ?x38 ?x30) $x41))))))))
(assert
 (let ((?x46 (/ 1.0 2.0)))
 (let ((?x44 (to_real s_e0_k0)))
 (let ((?x47 (- ?x44 ?x46)))
 (let ((?x52 (+ (* ?x46 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)))))
 (or (and (< ?x47 ?x52) (< ?x52 (+ ?x44 ?x46))) (= ?x52 ?x47)))))))
(assert
 (let ((?x46 (/ 1.0 2.0)))
 (let ((?x59 (to_real s_e0_k1)))
 (let ((?x60 (- ?x59 ?x46)))
 (let ((?x35 (to_real c_k1)))
 (let ((?x62 (/ 2.0 5.0)))
 (let ((?x63 (* ?x62 ?x35)))
 (or (and (< ?x60 ?x63) (< ?x63 (+ ?x59 ?x46))) (= ?x63 ?x60)))))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x117 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x116 (+ ?x117 0.0)))
(let ((?x145 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) 0.0))))
(let ((?x129 (* 1.0 ?x145)))
(let ((?x107 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) 0.0)))
(let ((?x109 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x107))))
(let (($x122 (and (and (<= ?x109 ?x116) (<= (- ?x109) ?x116)) (and (<= ?x129 ?x116) (<= (- ?x129) ?x116)))))
(let (($x76 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x76) (not $x122)))))))))))
(check-sat)
