; relcheck query c.acasr.step:10:u0:all
; expected status: unsat
; mode 10, abstract input ['4/125'], piece all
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
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (let ((?x280 (/ 1.0 200.0)))
 (>= eps ?x280)))
(assert
 (let ((?x199 (+ (* 1.0 eps) 0.0)))
 (let (($x171 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x199)))
 (let ((?x175 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x35 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x199)))
 (let ((?x94 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x94 ?x199) $x35) (and (<= ?x175 ?x199) $x171))))))))
(assert
 (let ((?x96 (/ 1.0 2.0)))
 (let ((?x64 (to_real s_e0_k0)))
 (let ((?x219 (- ?x64 ?x96)))
 (let ((?x249 (+ (* ?x96 (to_real c_k0)) (/ 36056.0 3125.0))))
 (or (and (< ?x219 ?x249) (< ?x249 (+ ?x64 ?x96))) (= ?x249 ?x219)))))))
(assert
 (let ((?x96 (/ 1.0 2.0)))
 (let ((?x79 (to_real s_e0_k1)))
 (let ((?x204 (- ?x79 ?x96)))
 (let ((?x156 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 3125.0))))
 (or (and (< ?x204 ?x156) (< ?x156 (+ ?x79 ?x96))) (= ?x156 ?x204)))))))
(assert
 (let (($x144 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x144 $x144)))
(assert
 (let ((?x132 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps)))))
(let ((?x140 (+ ?x132 0.0)))
(let ((?x177 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 312500.0)))))
(let ((?x86 (* 1.0 ?x177)))
(let ((?x224 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) (+ (* (/ 1.0 2.0) xi0) (/ 9014.0 78125.0)))))
(let ((?x169 (* 1.0 ?x224)))
(let (($x167 (and (and (<= ?x169 ?x140) (<= (- ?x169) ?x140)) (and (<= ?x86 ?x140) (<= (- ?x86) ?x140)))))
(let (($x144 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
(let (($x107 (or (not $x144) (not $x167))))
(or $x107 $x107)))))))))))
(check-sat)
