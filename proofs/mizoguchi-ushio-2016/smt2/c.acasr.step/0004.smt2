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
 (let ((?x33 (/ 1.0 200.0)))
 (>= eps ?x33)))
(assert
 (let ((?x40 (+ (* 1.0 eps) 0.0)))
 (let (($x28 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x40)))
 (let ((?x78 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x19 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x40)))
 (let ((?x44 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x44 ?x40) $x19) (and (<= ?x78 ?x40) $x28))))))))
(assert
 (let ((?x68 (/ 1.0 2.0)))
 (let ((?x70 (to_real s_e0_k0)))
 (let ((?x69 (- ?x70 ?x68)))
 (let ((?x73 (+ (* ?x68 (to_real c_k0)) (/ 36056.0 3125.0))))
 (or (and (< ?x69 ?x73) (< ?x73 (+ ?x70 ?x68))) (= ?x73 ?x69)))))))
(assert
 (let ((?x68 (/ 1.0 2.0)))
 (let ((?x67 (to_real s_e0_k1)))
 (let ((?x81 (- ?x67 ?x68)))
 (let ((?x24 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 39051.0 3125.0))))
 (or (and (< ?x81 ?x24) (< ?x24 (+ ?x67 ?x68))) (= ?x24 ?x81)))))))
(assert
 (let (($x54 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x54 $x54)))
(assert
 (let ((?x86 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps)))))
(let ((?x89 (+ ?x86 0.0)))
(let ((?x161 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 312500.0)))))
(let ((?x150 (* 1.0 ?x161)))
(let ((?x259 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) (+ (* (/ 1.0 2.0) xi0) (/ 9014.0 78125.0)))))
(let ((?x187 (* 1.0 ?x259)))
(let (($x289 (and (and (<= ?x187 ?x89) (<= (- ?x187) ?x89)) (and (<= ?x150 ?x89) (<= (- ?x150) ?x89)))))
(let (($x54 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
(let (($x228 (or (not $x54) (not $x289))))
(or $x228 $x228)))))))))))
(check-sat)
