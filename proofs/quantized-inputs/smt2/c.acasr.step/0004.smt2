; relcheck query c.acasr.step:run:u4:all
; expected status: unsat
; mode run, abstract input ['1/25'], piece all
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
 (let ((?x60 (+ (* 1.0 eps) 0.0)))
 (let (($x66 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x60)))
 (let ((?x64 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x23 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x60)))
 (let ((?x55 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x55 ?x60) $x23) (and (<= ?x64 ?x60) $x66))))))))
(assert
 (let ((?x44 (/ 1.0 2.0)))
 (let ((?x36 (to_real s_e0_k0)))
 (let ((?x37 (- ?x36 ?x44)))
 (let ((?x28 (+ (* ?x44 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 4.0)))
 (or (and (< ?x37 ?x28) (< ?x28 (+ ?x36 ?x44))) (= ?x28 ?x37)))))))
(assert
 (let ((?x44 (/ 1.0 2.0)))
 (let ((?x51 (to_real s_e0_k1)))
 (let ((?x52 (- ?x51 ?x44)))
 (let ((?x30 (+ (* (/ 2.0 5.0) (to_real c_k1)) 2.0)))
 (or (and (< ?x52 ?x30) (< ?x30 (+ ?x51 ?x44))) (= ?x30 ?x52)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x152 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x97 (+ ?x152 0.0)))
(let ((?x105 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 50.0)))))
(let ((?x156 (* 1.0 ?x105)))
(let ((?x173 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 1.0 25.0))))
(let ((?x122 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x173))))
(let (($x107 (and (and (<= ?x122 ?x97) (<= (- ?x122) ?x97)) (and (<= ?x156 ?x97) (<= (- ?x156) ?x97)))))
(let (($x74 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x74) (not $x107)))))))))))
(check-sat)
