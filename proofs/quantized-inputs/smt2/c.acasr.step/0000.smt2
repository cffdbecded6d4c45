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
 (let ((?x39 (/ 1.0 200.0)))
 (>= eps ?x39)))
(assert
 (let ((?x48 (+ (* 1.0 eps) 0.0)))
 (let (($x59 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x48)))
 (let ((?x56 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x51 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x48)))
 (let ((?x46 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x46 ?x48) $x51) (and (<= ?x56 ?x48) $x59))))))))
(assert
 (let ((?x64 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x65 (- ?x62 ?x64)))
 (let ((?x70 (+ (* ?x64 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)))))
 (or (and (< ?x65 ?x70) (< ?x70 (+ ?x62 ?x64))) (= ?x70 ?x65)))))))
(assert
 (let ((?x64 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x78 (- ?x77 ?x64)))
 (let ((?x53 (to_real c_k1)))
 (let ((?x80 (/ 2.0 5.0)))
 (let ((?x81 (* ?x80 ?x53)))
 (or (and (< ?x78 ?x81) (< ?x81 (+ ?x77 ?x64))) (= ?x81 ?x78)))))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x146 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x130 (+ ?x146 0.0)))
(let ((?x170 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) 0.0))))
(let ((?x171 (* 1.0 ?x170)))
(let ((?x115 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) 0.0)))
(let ((?x117 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x115))))
(let (($x176 (and (and (<= ?x117 ?x130) (<= (- ?x117) ?x130)) (and (<= ?x171 ?x130) (<= (- ?x171) ?x130)))))
(let (($x94 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x94) (not $x176)))))))))))
(check-sat)
