; relcheck query o.acsr.step:10:u1:all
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
 (let ((?x34 (/ 1.0 20.0)))
 (>= eps ?x34)))
(assert
 (let ((?x82 (+ (* 1.0 eps) 0.0)))
 (let (($x72 (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x82)))
 (let ((?x35 (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))))
 (let (($x78 (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x82)))
 (let ((?x104 (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))))
 (and (and (<= ?x104 ?x82) $x78) (and (<= ?x35 ?x82) $x72))))))))
(assert
 (let ((?x79 (/ 1.0 2.0)))
 (let ((?x50 (to_real s0_e0_k0)))
 (let ((?x27 (- ?x50 ?x79)))
 (let ((?x45 (+ (* ?x79 (to_real c_k0)) (/ 36056.0 15625.0))))
 (or (and (< ?x27 ?x45) (< ?x45 (+ ?x50 ?x79))) (= ?x45 ?x27)))))))
(assert
 (let ((?x79 (/ 1.0 2.0)))
 (let ((?x43 (to_real s0_e0_k1)))
 (let ((?x56 (- ?x43 ?x79)))
 (let ((?x51 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 15625.0))))
 (or (and (< ?x56 ?x51) (< ?x51 (+ ?x43 ?x79))) (= ?x51 ?x56)))))))
(assert
 (let ((?x135 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))))
(let ((?x209 (+ (* 1.0 ?x135) 0.0)))
(let ((?x99 (- (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 156250.0)) (* (/ 1.0 10.0) (to_real s0_e0_k1)))))
(let ((?x307 (* 1.0 ?x99)))
(let ((?x194 (- (+ (* (/ 1.0 2.0) xi0) (/ 18028.0 78125.0)) (* (/ 1.0 10.0) (to_real s0_e0_k0)))))
(let ((?x179 (* 1.0 ?x194)))
(let (($x109 (and (and (<= ?x179 ?x209) (<= (- ?x179) ?x209)) (and (<= ?x307 ?x209) (<= (- ?x307) ?x209)))))
(let (($x100 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x115 (or (not $x100) (not $x109))))
(or (not (and $x100 $x100)) $x115 $x115)))))))))))
(check-sat)
