; relcheck query o.acsr.step:10:u0:all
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
 (let ((?x46 (/ 1.0 20.0)))
 (>= eps ?x46)))
(assert
 (let ((?x70 (+ (* 1.0 eps) 0.0)))
 (let (($x73 (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x70)))
 (let ((?x56 (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))))
 (let (($x85 (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x70)))
 (let ((?x58 (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))))
 (and (and (<= ?x58 ?x70) $x85) (and (<= ?x56 ?x70) $x73))))))))
(assert
 (let ((?x22 (/ 1.0 2.0)))
 (let ((?x78 (to_real s0_e0_k0)))
 (let ((?x19 (- ?x78 ?x22)))
 (let ((?x88 (+ (* ?x22 (to_real c_k0)) (/ 18028.0 15625.0))))
 (or (and (< ?x19 ?x88) (< ?x88 (+ ?x78 ?x22))) (= ?x88 ?x19)))))))
(assert
 (let ((?x22 (/ 1.0 2.0)))
 (let ((?x29 (to_real s0_e0_k1)))
 (let ((?x32 (- ?x29 ?x22)))
 (let ((?x48 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 31250.0))))
 (or (and (< ?x32 ?x48) (< ?x48 (+ ?x29 ?x22))) (= ?x48 ?x32)))))))
(assert
 (let ((?x196 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))))
(let ((?x230 (+ (* 1.0 ?x196) 0.0)))
(let ((?x189 (- (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 312500.0)) (* (/ 1.0 10.0) (to_real s0_e0_k1)))))
(let ((?x109 (* 1.0 ?x189)))
(let ((?x262 (- (+ (* (/ 1.0 2.0) xi0) (/ 9014.0 78125.0)) (* (/ 1.0 10.0) (to_real s0_e0_k0)))))
(let ((?x120 (* 1.0 ?x262)))
(let (($x161 (and (and (<= ?x120 ?x230) (<= (- ?x120) ?x230)) (and (<= ?x109 ?x230) (<= (- ?x109) ?x230)))))
(let (($x163 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x131 (or (not $x163) (not $x161))))
(or (not (and $x163 $x163)) $x131 $x131)))))))))))
(check-sat)
