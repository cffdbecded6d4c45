; relcheck query c.acasr.step:11:u0:all
; expected status: unsat
; mode 11, abstract input ['4/125'], piece all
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
 (let ((?x137 (/ 1.0 200.0)))
 (>= eps ?x137)))
(assert
 (let ((?x166 (+ (* 1.0 eps) 0.0)))
 (let (($x203 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x166)))
 (let ((?x200 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x136 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x166)))
 (let ((?x165 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x165 ?x166) $x136) (and (<= ?x200 ?x166) $x203))))))))
(assert
 (let ((?x104 (/ 1.0 2.0)))
 (let ((?x64 (to_real s_e0_k0)))
 (let ((?x160 (- ?x64 ?x104)))
 (let ((?x233 (+ (* ?x104 (to_real c_k0)) (/ 36056.0 3125.0))))
 (or (and (< ?x160 ?x233) (< ?x233 (+ ?x64 ?x104))) (= ?x233 ?x160)))))))
(assert
 (let ((?x104 (/ 1.0 2.0)))
 (let ((?x79 (to_real s_e0_k1)))
 (let ((?x52 (- ?x79 ?x104)))
 (let ((?x144 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 3125.0))))
 (or (and (< ?x52 ?x144) (< ?x144 (+ ?x79 ?x104))) (= ?x144 ?x52)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40))))
(assert
 (let ((?x60 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps)))))
(let ((?x39 (+ ?x60 0.0)))
(let ((?x177 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 312500.0)))))
(let ((?x198 (* 1.0 ?x177)))
(let ((?x195 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) (+ (* (/ 1.0 2.0) xi0) (/ 9014.0 78125.0)))))
(let ((?x157 (* 1.0 ?x195)))
(let (($x284 (and (and (<= ?x157 ?x39) (<= (- ?x157) ?x39)) (and (<= ?x198 ?x39) (<= (- ?x198) ?x39)))))
(let (($x138 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
(or (not $x138) (not $x284)))))))))))
(check-sat)
