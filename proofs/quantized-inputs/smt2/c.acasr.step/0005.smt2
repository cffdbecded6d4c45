; relcheck query c.acasr.step:run:u5:all
; expected status: unsat
; mode run, abstract input ['1/20'], piece all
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
 (let ((?x75 (/ 1.0 200.0)))
 (>= eps ?x75)))
(assert
 (let ((?x34 (+ (* 1.0 eps) 0.0)))
 (let (($x40 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x34)))
 (let ((?x42 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x59 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x34)))
 (let ((?x27 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x27 ?x34) $x59) (and (<= ?x42 ?x34) $x40))))))))
(assert
 (let ((?x47 (/ 1.0 2.0)))
 (let ((?x19 (to_real s_e0_k0)))
 (let ((?x24 (- ?x19 ?x47)))
 (let ((?x63 (+ (* ?x47 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 5.0)))
 (or (and (< ?x24 ?x63) (< ?x63 (+ ?x19 ?x47))) (= ?x63 ?x24)))))))
(assert
 (let ((?x47 (/ 1.0 2.0)))
 (let ((?x22 (to_real s_e0_k1)))
 (let ((?x23 (- ?x22 ?x47)))
 (let ((?x64 (+ (* (/ 2.0 5.0) (to_real c_k1)) (/ 5.0 2.0))))
 (or (and (< ?x23 ?x64) (< ?x64 (+ ?x22 ?x47))) (= ?x64 ?x23)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x129 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x157 (+ ?x129 0.0)))
(let ((?x142 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 1.0 40.0)))))
(let ((?x191 (* 1.0 ?x142)))
(let ((?x99 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 1.0 20.0))))
(let ((?x103 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x99))))
(let (($x190 (and (and (<= ?x103 ?x157) (<= (- ?x103) ?x157)) (and (<= ?x191 ?x157) (<= (- ?x191) ?x157)))))
(let (($x136 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x136) (not $x190)))))))))))
(check-sat)
