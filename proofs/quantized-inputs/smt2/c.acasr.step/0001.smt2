; relcheck query c.acasr.step:run:u1:all
; expected status: unsat
; mode run, abstract input ['1/100'], piece all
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
 (let ((?x93 (/ 1.0 200.0)))
 (>= eps ?x93)))
(assert
 (let ((?x68 (+ (* 1.0 eps) 0.0)))
 (let (($x104 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x68)))
 (let ((?x39 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x148 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x68)))
 (let ((?x64 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x64 ?x68) $x148) (and (<= ?x39 ?x68) $x104))))))))
(assert
 (let ((?x137 (/ 1.0 2.0)))
 (let ((?x62 (to_real s_e0_k0)))
 (let ((?x145 (- ?x62 ?x137)))
 (let ((?x152 (+ (* ?x137 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 1.0)))
 (or (and (< ?x145 ?x152) (< ?x152 (+ ?x62 ?x137))) (= ?x152 ?x145)))))))
(assert
 (let ((?x137 (/ 1.0 2.0)))
 (let ((?x77 (to_real s_e0_k1)))
 (let ((?x170 (- ?x77 ?x137)))
 (let ((?x173 (+ (* (/ 2.0 5.0) (to_real c_k1)) ?x137)))
 (or (and (< ?x170 ?x173) (< ?x173 (+ ?x77 ?x137))) (= ?x173 ?x170)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x57 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x153 (+ ?x57 0.0)))
(let ((?x60 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 200.0)))))
(let ((?x46 (* 1.0 ?x60)))
(let ((?x41 (/ 1.0 100.0)))
(let ((?x163 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) ?x41)))
(let ((?x97 (* 1.0 (- (* ?x41 (to_real s_e0_k0)) ?x163))))
(let (($x147 (and (and (<= ?x97 ?x153) (<= (- ?x97) ?x153)) (and (<= ?x46 ?x153) (<= (- ?x46) ?x153)))))
(let (($x69 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x69) (not $x147))))))))))))
(check-sat)
