; relcheck query c.acasr.step:10:u1:all
; expected status: unsat
; mode 10, abstract input ['8/125'], piece all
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
 (let ((?x60 (/ 1.0 200.0)))
 (>= eps ?x60)))
(assert
 (let ((?x77 (+ (* 1.0 eps) 0.0)))
 (let (($x69 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x77)))
 (let ((?x52 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x24 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x77)))
 (let ((?x18 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x18 ?x77) $x24) (and (<= ?x52 ?x77) $x69))))))))
(assert
 (let ((?x79 (/ 1.0 2.0)))
 (let ((?x66 (to_real s_e0_k0)))
 (let ((?x73 (- ?x66 ?x79)))
 (let ((?x76 (+ (* ?x79 (to_real c_k0)) (/ 72112.0 3125.0))))
 (or (and (< ?x73 ?x76) (< ?x76 (+ ?x66 ?x79))) (= ?x76 ?x73)))))))
(assert
 (let ((?x79 (/ 1.0 2.0)))
 (let ((?x41 (to_real s_e0_k1)))
 (let ((?x40 (- ?x41 ?x79)))
 (let ((?x50 (+ (* (/ 1.0 4.0) (to_real c_k1)) (/ 78102.0 3125.0))))
 (or (and (< ?x40 ?x50) (< ?x50 (+ ?x41 ?x79))) (= ?x50 ?x40)))))))
(assert
 (let (($x71 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x71 $x71)))
(assert
 (let ((?x51 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps)))))
(let ((?x103 (+ ?x51 0.0)))
(let ((?x86 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 1.0 4.0) xi1) (/ 39051.0 156250.0)))))
(let ((?x89 (* 1.0 ?x86)))
(let ((?x129 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) (+ (* (/ 1.0 2.0) xi0) (/ 18028.0 78125.0)))))
(let ((?x205 (* 1.0 ?x129)))
(let (($x165 (and (and (<= ?x205 ?x103) (<= (- ?x205) ?x103)) (and (<= ?x89 ?x103) (<= (- ?x89) ?x103)))))
(let (($x71 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
(let (($x172 (or (not $x71) (not $x165))))
(or $x172 $x172)))))))))))
(check-sat)
