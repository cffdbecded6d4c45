; relcheck query o.acsr.step:11:u1:all
; expected status: unsat
(set-info :status unsat)
; benchmark generated from python API
(set-info :status unknown)
(declare-fun c_k0 () Int)
(declare-fun c_k1 () Int)
(declare-fun eps () Real)
(declare-fun xi1 () Real)
(declare-fun xi0 () Real)
(declare-fun s0_e0_k0 () Int)
(declare-fun s0_e0_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (let ((?x72 (/ 1.0 20.0)))
 (>= eps ?x72)))
(assert
 (let ((?x22 (+ (* 1.0 eps) 0.0)))
 (let (($x23 (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x22)))
 (let ((?x104 (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))))
 (let (($x26 (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x22)))
 (let ((?x33 (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))))
 (and (and (<= ?x33 ?x22) $x26) (and (<= ?x104 ?x22) $x23))))))))
(assert
 (let ((?x18 (/ 1.0 2.0)))
 (let ((?x19 (to_real s0_e0_k0)))
 (let ((?x17 (- ?x19 ?x18)))
 (let ((?x62 (+ (* ?x18 (to_real c_k0)) (/ 36056.0 15625.0))))
 (or (and (< ?x17 ?x62) (< ?x62 (+ ?x19 ?x18))) (= ?x62 ?x17)))))))
(assert
 (let ((?x18 (/ 1.0 2.0)))
 (let ((?x59 (to_real s0_e0_k1)))
 (let ((?x58 (- ?x59 ?x18)))
 (let ((?x85 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 15625.0))))
 (or (and (< ?x58 ?x85) (< ?x85 (+ ?x59 ?x18))) (= ?x85 ?x58)))))))
(assert
 (let ((?x220 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))))
(let ((?x149 (+ (* 1.0 ?x220) 0.0)))
(let ((?x129 (- (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 156250.0)) (* (/ 1.0 10.0) (to_real s0_e0_k1)))))
(let ((?x136 (* 1.0 ?x129)))
(let ((?x189 (- (+ (* (/ 1.0 2.0) xi0) (/ 18028.0 78125.0)) (* (/ 1.0 10.0) (to_real s0_e0_k0)))))
(let ((?x44 (* 1.0 ?x189)))
(let (($x292 (and (and (<= ?x44 ?x149) (<= (- ?x44) ?x149)) (and (<= ?x136 ?x149) (<= (- ?x136) ?x149)))))
(let (($x100 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x135 (not $x100)))
(or $x135 (or $x135 (not $x292)))))))))))))
(check-sat)
