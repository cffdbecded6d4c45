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
 (let ((?x73 (/ 1.0 200.0)))
 (>= eps ?x73)))
(assert
 (let ((?x43 (+ (* 1.0 eps) 0.0)))
 (let (($x35 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x43)))
 (let ((?x205 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x234 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x43)))
 (let ((?x116 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x116 ?x43) $x234) (and (<= ?x205 ?x43) $x35))))))))
(assert
 (let ((?x179 (/ 1.0 2.0)))
 (let ((?x64 (to_real s_e0_k0)))
 (let ((?x273 (- ?x64 ?x179)))
 (let ((?x244 (+ (* ?x179 (to_real c_k0)) (/ 36056.0 3125.0))))
 (or (and (< ?x273 ?x244) (< ?x244 (+ ?x64 ?x179))) (= ?x244 ?x273)))))))
(assert
 (let ((?x179 (/ 1.0 2.0)))
 (let ((?x79 (to_real s_e0_k1)))
 (let ((?x208 (- ?x79 ?x179)))
 (let ((?x231 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 3125.0))))
 (or (and (< ?x208 ?x231) (< ?x231 (+ ?x79 ?x179))) (= ?x231 ?x208)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40))))
(assert
 (let ((?x177 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps)))))
(let ((?x86 (+ ?x177 0.0)))
(let ((?x169 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 312500.0)))))
(let ((?x70 (* 1.0 ?x169)))
(let ((?x42 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) (+ (* (/ 1.0 2.0) xi0) (/ 9014.0 78125.0)))))
(let ((?x140 (* 1.0 ?x42)))
(let (($x151 (and (and (<= ?x140 ?x86) (<= (- ?x140) ?x86)) (and (<= ?x70 ?x86) (<= (- ?x70) ?x86)))))
(let (($x204 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
(or (not $x204) (not $x151)))))))))))
(check-sat)
