; relcheck query o.acsr.step:00:u0:blocked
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
(let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x76 (and $x159 $x159 $x220 $x220)))
(let (($x104 (not $x76)))
(and $x104))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e0:coord0:+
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x221 (* (/ 1.0 2.0) xi0)))
(let ((?x222 (+ 0.0 ?x221)))
(let ((?x224 (+ ?x222 (/ 9014.0 78125.0))))
(let ((?x74 (* 1.0 (- ?x224 ?x157))))
(let (($x75 (> ?x74 ?x139)))
(let (($x179 (or $x75)))
(and $x179)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e0:coord0:-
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x221 (* (/ 1.0 2.0) xi0)))
(let ((?x222 (+ 0.0 ?x221)))
(let ((?x224 (+ ?x222 (/ 9014.0 78125.0))))
(let ((?x74 (* 1.0 (- ?x224 ?x157))))
(let (($x200 (> (- ?x74) ?x139)))
(let (($x202 (or $x200)))
(and $x202)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e0:coord1:+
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x225 (* (/ 1.0 4.0) xi1)))
(let ((?x226 (+ 0.0 ?x225)))
(let ((?x228 (+ ?x226 (/ 39051.0 312500.0))))
(let ((?x135 (* 1.0 (- ?x228 ?x158))))
(let (($x100 (> ?x135 ?x139)))
(let (($x232 (or $x100)))
(and $x232)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e0:coord1:-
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x225 (* (/ 1.0 4.0) xi1)))
(let ((?x226 (+ 0.0 ?x225)))
(let ((?x228 (+ ?x226 (/ 39051.0 312500.0))))
(let ((?x135 (* 1.0 (- ?x228 ?x158))))
(let (($x68 (> (- ?x135) ?x139)))
(let (($x230 (or $x68)))
(and $x230)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e1:coord0:+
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x221 (* (/ 1.0 2.0) xi0)))
(let ((?x222 (+ 0.0 ?x221)))
(let ((?x224 (+ ?x222 (/ 9014.0 78125.0))))
(let ((?x74 (* 1.0 (- ?x224 ?x157))))
(let (($x75 (> ?x74 ?x139)))
(let (($x198 (or $x75)))
(and $x198)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e1:coord0:-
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x221 (* (/ 1.0 2.0) xi0)))
(let ((?x222 (+ 0.0 ?x221)))
(let ((?x224 (+ ?x222 (/ 9014.0 78125.0))))
(let ((?x74 (* 1.0 (- ?x224 ?x157))))
(let (($x200 (> (- ?x74) ?x139)))
(let (($x180 (or $x200)))
(and $x180)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e1:coord1:+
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x225 (* (/ 1.0 4.0) xi1)))
(let ((?x226 (+ 0.0 ?x225)))
(let ((?x228 (+ ?x226 (/ 39051.0 312500.0))))
(let ((?x135 (* 1.0 (- ?x228 ?x158))))
(let (($x100 (> ?x135 ?x139)))
(let (($x105 (or $x100)))
(and $x105)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e1:coord1:-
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x225 (* (/ 1.0 4.0) xi1)))
(let ((?x226 (+ 0.0 ?x225)))
(let ((?x228 (+ ?x226 (/ 39051.0 312500.0))))
(let ((?x135 (* 1.0 (- ?x228 ?x158))))
(let (($x68 (> (- ?x135) ?x139)))
(let (($x145 (or $x68)))
(and $x145)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e2:coord0:+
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x234 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e2_k0))))))
(let (($x235 (> ?x234 ?x139)))
(let (($x65 (or $x235)))
(and $x65))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e2:coord0:-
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x234 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e2_k0))))))
(let (($x105 (> (- ?x234) ?x139)))
(let (($x201 (or $x105)))
(and $x201))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e2:coord1:+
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x179 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e2_k1))))))
(let (($x231 (> ?x179 ?x139)))
(let (($x239 (or $x231)))
(and $x239))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e2:coord1:-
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x179 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e2_k1))))))
(let (($x70 (> (- ?x179) ?x139)))
(let (($x104 (or $x70)))
(and $x104))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e3:coord0:+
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x234 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e2_k0))))))
(let (($x235 (> ?x234 ?x139)))
(let (($x81 (or $x235)))
(and $x81))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e3:coord0:-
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x234 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e2_k0))))))
(let (($x105 (> (- ?x234) ?x139)))
(let (($x232 (or $x105)))
(and $x232))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e3:coord1:+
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x179 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e2_k1))))))
(let (($x231 (> ?x179 ?x139)))
(let (($x102 (or $x231)))
(and $x102))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u0:e3:coord1:-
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x44) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x44) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x94 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x92 (+ (/ 18028.0 15625.0) ?x91)))
 (or (and (< ?x94 ?x92) (< ?x92 (+ ?x93 (/ 1.0 2.0)))) (= ?x92 ?x94))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x129 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x127 (+ (/ 39051.0 31250.0) ?x126)))
 (or (and (< ?x129 ?x127) (< ?x127 (+ ?x128 (/ 1.0 2.0)))) (= ?x127 ?x129))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x164 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x162 (+ 0.0 ?x91)))
 (or (and (< ?x164 ?x162) (< ?x162 (+ ?x163 (/ 1.0 2.0)))) (= ?x162 ?x164))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x192 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x126 (* (/ 1.0 4.0) ?x33)))
 (let ((?x190 (+ 0.0 ?x126)))
 (or (and (< ?x192 ?x190) (< ?x190 (+ ?x191 (/ 1.0 2.0)))) (= ?x190 ?x192))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x179 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e2_k1))))))
(let (($x70 (> (- ?x179) ?x139)))
(let (($x209 (or $x70)))
(and $x209))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:blocked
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x131) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x131))))
 (let (($x96 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x131) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x131))))
 (and $x96 $x101)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x185 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x176 (+ (/ 36056.0 15625.0) ?x175)))
 (or (and (< ?x185 ?x176) (< ?x176 (+ ?x93 (/ 1.0 2.0)))) (= ?x176 ?x185))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x71 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x79 (+ (/ 39051.0 15625.0) ?x211)))
 (or (and (< ?x71 ?x79) (< ?x79 (+ ?x128 (/ 1.0 2.0)))) (= ?x79 ?x71))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x14 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x15 (+ 0.0 ?x175)))
 (or (and (< ?x14 ?x15) (< ?x15 (+ ?x163 (/ 1.0 2.0)))) (= ?x15 ?x14))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x202 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x243 (+ 0.0 ?x211)))
 (or (and (< ?x202 ?x243) (< ?x243 (+ ?x191 (/ 1.0 2.0)))) (= ?x243 ?x202))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
(let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x76 (and $x159 $x159 $x220 $x220)))
(let (($x49 (not $x76)))
(and $x49))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e0:coord0:+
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x131) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x131))))
 (let (($x96 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x131) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x131))))
 (and $x96 $x101)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x185 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x176 (+ (/ 36056.0 15625.0) ?x175)))
 (or (and (< ?x185 ?x176) (< ?x176 (+ ?x93 (/ 1.0 2.0)))) (= ?x176 ?x185))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x71 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x79 (+ (/ 39051.0 15625.0) ?x211)))
 (or (and (< ?x71 ?x79) (< ?x79 (+ ?x128 (/ 1.0 2.0)))) (= ?x79 ?x71))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x14 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x15 (+ 0.0 ?x175)))
 (or (and (< ?x14 ?x15) (< ?x15 (+ ?x163 (/ 1.0 2.0)))) (= ?x15 ?x14))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x202 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x243 (+ 0.0 ?x211)))
 (or (and (< ?x202 ?x243) (< ?x243 (+ ?x191 (/ 1.0 2.0)))) (= ?x243 ?x202))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x221 (* (/ 1.0 2.0) xi0)))
(let ((?x222 (+ 0.0 ?x221)))
(let ((?x259 (+ ?x222 (/ 18028.0 78125.0))))
(let ((?x84 (* 1.0 (- ?x259 ?x157))))
(let (($x146 (> ?x84 ?x139)))
(let (($x145 (or $x146)))
(and $x145)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e0:coord0:-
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x131) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x131))))
 (let (($x96 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x131) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x131))))
 (and $x96 $x101)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x185 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x176 (+ (/ 36056.0 15625.0) ?x175)))
 (or (and (< ?x185 ?x176) (< ?x176 (+ ?x93 (/ 1.0 2.0)))) (= ?x176 ?x185))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x71 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x79 (+ (/ 39051.0 15625.0) ?x211)))
 (or (and (< ?x71 ?x79) (< ?x79 (+ ?x128 (/ 1.0 2.0)))) (= ?x79 ?x71))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x14 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x15 (+ 0.0 ?x175)))
 (or (and (< ?x14 ?x15) (< ?x15 (+ ?x163 (/ 1.0 2.0)))) (= ?x15 ?x14))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x202 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x243 (+ 0.0 ?x211)))
 (or (and (< ?x202 ?x243) (< ?x243 (+ ?x191 (/ 1.0 2.0)))) (= ?x243 ?x202))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x221 (* (/ 1.0 2.0) xi0)))
(let ((?x222 (+ 0.0 ?x221)))
(let ((?x259 (+ ?x222 (/ 18028.0 78125.0))))
(let ((?x84 (* 1.0 (- ?x259 ?x157))))
(let (($x207 (> (- ?x84) ?x139)))
(let (($x250 (or $x207)))
(and $x250)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e0:coord1:+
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x131) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x131))))
 (let (($x96 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x131) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x131))))
 (and $x96 $x101)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x185 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x176 (+ (/ 36056.0 15625.0) ?x175)))
 (or (and (< ?x185 ?x176) (< ?x176 (+ ?x93 (/ 1.0 2.0)))) (= ?x176 ?x185))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x71 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x79 (+ (/ 39051.0 15625.0) ?x211)))
 (or (and (< ?x71 ?x79) (< ?x79 (+ ?x128 (/ 1.0 2.0)))) (= ?x79 ?x71))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x14 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x15 (+ 0.0 ?x175)))
 (or (and (< ?x14 ?x15) (< ?x15 (+ ?x163 (/ 1.0 2.0)))) (= ?x15 ?x14))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x202 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x243 (+ 0.0 ?x211)))
 (or (and (< ?x202 ?x243) (< ?x243 (+ ?x191 (/ 1.0 2.0)))) (= ?x243 ?x202))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x225 (* (/ 1.0 4.0) xi1)))
(let ((?x226 (+ 0.0 ?x225)))
(let ((?x261 (+ ?x226 (/ 39051.0 156250.0))))
(let ((?x232 (* 1.0 (- ?x261 ?x158))))
(let (($x61 (> ?x232 ?x139)))
(let (($x120 (or $x61)))
(and $x120)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e0:coord1:-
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x131) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x131))))
 (let (($x96 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x131) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x131))))
 (and $x96 $x101)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x185 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x176 (+ (/ 36056.0 15625.0) ?x175)))
 (or (and (< ?x185 ?x176) (< ?x176 (+ ?x93 (/ 1.0 2.0)))) (= ?x176 ?x185))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x71 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x79 (+ (/ 39051.0 15625.0) ?x211)))
 (or (and (< ?x71 ?x79) (< ?x79 (+ ?x128 (/ 1.0 2.0)))) (= ?x79 ?x71))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x14 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x15 (+ 0.0 ?x175)))
 (or (and (< ?x14 ?x15) (< ?x15 (+ ?x163 (/ 1.0 2.0)))) (= ?x15 ?x14))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x202 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x243 (+ 0.0 ?x211)))
 (or (and (< ?x202 ?x243) (< ?x243 (+ ?x191 (/ 1.0 2.0)))) (= ?x243 ?x202))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x225 (* (/ 1.0 4.0) xi1)))
(let ((?x226 (+ 0.0 ?x225)))
(let ((?x261 (+ ?x226 (/ 39051.0 156250.0))))
(let ((?x232 (* 1.0 (- ?x261 ?x158))))
(let (($x142 (> (- ?x232) ?x139)))
(let (($x179 (or $x142)))
(and $x179)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e1:coord0:+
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x131) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x131))))
 (let (($x96 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x131) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x131))))
 (and $x96 $x101)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x185 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x176 (+ (/ 36056.0 15625.0) ?x175)))
 (or (and (< ?x185 ?x176) (< ?x176 (+ ?x93 (/ 1.0 2.0)))) (= ?x176 ?x185))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x71 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x79 (+ (/ 39051.0 15625.0) ?x211)))
 (or (and (< ?x71 ?x79) (< ?x79 (+ ?x128 (/ 1.0 2.0)))) (= ?x79 ?x71))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x14 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x15 (+ 0.0 ?x175)))
 (or (and (< ?x14 ?x15) (< ?x15 (+ ?x163 (/ 1.0 2.0)))) (= ?x15 ?x14))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x202 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x243 (+ 0.0 ?x211)))
 (or (and (< ?x202 ?x243) (< ?x243 (+ ?x191 (/ 1.0 2.0)))) (= ?x243 ?x202))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x221 (* (/ 1.0 2.0) xi0)))
(let ((?x222 (+ 0.0 ?x221)))
(let ((?x259 (+ ?x222 (/ 18028.0 78125.0))))
(let ((?x84 (* 1.0 (- ?x259 ?x157))))
(let (($x146 (> ?x84 ?x139)))
(let (($x251 (or $x146)))
(and $x251)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e1:coord0:-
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x131) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x131))))
 (let (($x96 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x131) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x131))))
 (and $x96 $x101)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x185 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x176 (+ (/ 36056.0 15625.0) ?x175)))
 (or (and (< ?x185 ?x176) (< ?x176 (+ ?x93 (/ 1.0 2.0)))) (= ?x176 ?x185))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x71 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x79 (+ (/ 39051.0 15625.0) ?x211)))
 (or (and (< ?x71 ?x79) (< ?x79 (+ ?x128 (/ 1.0 2.0)))) (= ?x79 ?x71))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x14 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x15 (+ 0.0 ?x175)))
 (or (and (< ?x14 ?x15) (< ?x15 (+ ?x163 (/ 1.0 2.0)))) (= ?x15 ?x14))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x202 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x243 (+ 0.0 ?x211)))
 (or (and (< ?x202 ?x243) (< ?x243 (+ ?x191 (/ 1.0 2.0)))) (= ?x243 ?x202))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x221 (* (/ 1.0 2.0) xi0)))
(let ((?x222 (+ 0.0 ?x221)))
(let ((?x259 (+ ?x222 (/ 18028.0 78125.0))))
(let ((?x84 (* 1.0 (- ?x259 ?x157))))
(let (($x207 (> (- ?x84) ?x139)))
(let (($x102 (or $x207)))
(and $x102)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e1:coord1:+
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x131) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x131))))
 (let (($x96 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x131) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x131))))
 (and $x96 $x101)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x185 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x176 (+ (/ 36056.0 15625.0) ?x175)))
 (or (and (< ?x185 ?x176) (< ?x176 (+ ?x93 (/ 1.0 2.0)))) (= ?x176 ?x185))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x71 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x79 (+ (/ 39051.0 15625.0) ?x211)))
 (or (and (< ?x71 ?x79) (< ?x79 (+ ?x128 (/ 1.0 2.0)))) (= ?x79 ?x71))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x14 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x15 (+ 0.0 ?x175)))
 (or (and (< ?x14 ?x15) (< ?x15 (+ ?x163 (/ 1.0 2.0)))) (= ?x15 ?x14))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x202 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x243 (+ 0.0 ?x211)))
 (or (and (< ?x202 ?x243) (< ?x243 (+ ?x191 (/ 1.0 2.0)))) (= ?x243 ?x202))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x225 (* (/ 1.0 4.0) xi1)))
(let ((?x226 (+ 0.0 ?x225)))
(let ((?x261 (+ ?x226 (/ 39051.0 156250.0))))
(let ((?x232 (* 1.0 (- ?x261 ?x158))))
(let (($x61 (> ?x232 ?x139)))
(let (($x49 (or $x61)))
(and $x49)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e1:coord1:-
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x131) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x131))))
 (let (($x96 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x131) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x131))))
 (and $x96 $x101)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x185 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x176 (+ (/ 36056.0 15625.0) ?x175)))
 (or (and (< ?x185 ?x176) (< ?x176 (+ ?x93 (/ 1.0 2.0)))) (= ?x176 ?x185))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x71 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x79 (+ (/ 39051.0 15625.0) ?x211)))
 (or (and (< ?x71 ?x79) (< ?x79 (+ ?x128 (/ 1.0 2.0)))) (= ?x79 ?x71))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x14 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x15 (+ 0.0 ?x175)))
 (or (and (< ?x14 ?x15) (< ?x15 (+ ?x163 (/ 1.0 2.0)))) (= ?x15 ?x14))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x202 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x243 (+ 0.0 ?x211)))
 (or (and (< ?x202 ?x243) (< ?x243 (+ ?x191 (/ 1.0 2.0)))) (= ?x243 ?x202))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x225 (* (/ 1.0 4.0) xi1)))
(let ((?x226 (+ 0.0 ?x225)))
(let ((?x261 (+ ?x226 (/ 39051.0 156250.0))))
(let ((?x232 (* 1.0 (- ?x261 ?x158))))
(let (($x142 (> (- ?x232) ?x139)))
(let (($x28 (or $x142)))
(and $x28)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e2:coord0:+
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x131) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x131))))
 (let (($x96 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x131) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x131))))
 (and $x96 $x101)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x185 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x176 (+ (/ 36056.0 15625.0) ?x175)))
 (or (and (< ?x185 ?x176) (< ?x176 (+ ?x93 (/ 1.0 2.0)))) (= ?x176 ?x185))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x71 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x79 (+ (/ 39051.0 15625.0) ?x211)))
 (or (and (< ?x71 ?x79) (< ?x79 (+ ?x128 (/ 1.0 2.0)))) (= ?x79 ?x71))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x14 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x15 (+ 0.0 ?x175)))
 (or (and (< ?x14 ?x15) (< ?x15 (+ ?x163 (/ 1.0 2.0)))) (= ?x15 ?x14))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x202 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x243 (+ 0.0 ?x211)))
 (or (and (< ?x202 ?x243) (< ?x243 (+ ?x191 (/ 1.0 2.0)))) (= ?x243 ?x202))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x62 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e2_k0))))))
(let (($x47 (> ?x62 ?x139)))
(let (($x120 (or $x47)))
(and $x120))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e2:coord0:-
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x131) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x131))))
 (let (($x96 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x131) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x131))))
 (and $x96 $x101)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x185 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x176 (+ (/ 36056.0 15625.0) ?x175)))
 (or (and (< ?x185 ?x176) (< ?x176 (+ ?x93 (/ 1.0 2.0)))) (= ?x176 ?x185))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x71 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x79 (+ (/ 39051.0 15625.0) ?x211)))
 (or (and (< ?x71 ?x79) (< ?x79 (+ ?x128 (/ 1.0 2.0)))) (= ?x79 ?x71))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x14 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x15 (+ 0.0 ?x175)))
 (or (and (< ?x14 ?x15) (< ?x15 (+ ?x163 (/ 1.0 2.0)))) (= ?x15 ?x14))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x202 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x243 (+ 0.0 ?x211)))
 (or (and (< ?x202 ?x243) (< ?x243 (+ ?x191 (/ 1.0 2.0)))) (= ?x243 ?x202))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x62 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e2_k0))))))
(let (($x49 (> (- ?x62) ?x139)))
(let (($x150 (or $x49)))
(and $x150))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e2:coord1:+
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x131) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x131))))
 (let (($x96 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x131) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x131))))
 (and $x96 $x101)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x185 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x176 (+ (/ 36056.0 15625.0) ?x175)))
 (or (and (< ?x185 ?x176) (< ?x176 (+ ?x93 (/ 1.0 2.0)))) (= ?x176 ?x185))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x71 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x79 (+ (/ 39051.0 15625.0) ?x211)))
 (or (and (< ?x71 ?x79) (< ?x79 (+ ?x128 (/ 1.0 2.0)))) (= ?x79 ?x71))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x14 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x15 (+ 0.0 ?x175)))
 (or (and (< ?x14 ?x15) (< ?x15 (+ ?x163 (/ 1.0 2.0)))) (= ?x15 ?x14))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x202 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x243 (+ 0.0 ?x211)))
 (or (and (< ?x202 ?x243) (< ?x243 (+ ?x191 (/ 1.0 2.0)))) (= ?x243 ?x202))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x8 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e2_k1))))))
(let (($x145 (> ?x8 ?x139)))
(let (($x64 (or $x145)))
(and $x64))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e2:coord1:-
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x131) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x131))))
 (let (($x96 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x131) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x131))))
 (and $x96 $x101)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x185 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x176 (+ (/ 36056.0 15625.0) ?x175)))
 (or (and (< ?x185 ?x176) (< ?x176 (+ ?x93 (/ 1.0 2.0)))) (= ?x176 ?x185))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x71 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x79 (+ (/ 39051.0 15625.0) ?x211)))
 (or (and (< ?x71 ?x79) (< ?x79 (+ ?x128 (/ 1.0 2.0)))) (= ?x79 ?x71))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x14 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x15 (+ 0.0 ?x175)))
 (or (and (< ?x14 ?x15) (< ?x15 (+ ?x163 (/ 1.0 2.0)))) (= ?x15 ?x14))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x202 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x243 (+ 0.0 ?x211)))
 (or (and (< ?x202 ?x243) (< ?x243 (+ ?x191 (/ 1.0 2.0)))) (= ?x243 ?x202))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x8 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e2_k1))))))
(let (($x10 (> (- ?x8) ?x139)))
(let (($x109 (or $x10)))
(and $x109))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e3:coord0:+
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x131) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x131))))
 (let (($x96 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x131) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x131))))
 (and $x96 $x101)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x185 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x176 (+ (/ 36056.0 15625.0) ?x175)))
 (or (and (< ?x185 ?x176) (< ?x176 (+ ?x93 (/ 1.0 2.0)))) (= ?x176 ?x185))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x71 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x79 (+ (/ 39051.0 15625.0) ?x211)))
 (or (and (< ?x71 ?x79) (< ?x79 (+ ?x128 (/ 1.0 2.0)))) (= ?x79 ?x71))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x14 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x15 (+ 0.0 ?x175)))
 (or (and (< ?x14 ?x15) (< ?x15 (+ ?x163 (/ 1.0 2.0)))) (= ?x15 ?x14))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x202 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x243 (+ 0.0 ?x211)))
 (or (and (< ?x202 ?x243) (< ?x243 (+ ?x191 (/ 1.0 2.0)))) (= ?x243 ?x202))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x62 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e2_k0))))))
(let (($x47 (> ?x62 ?x139)))
(let (($x252 (or $x47)))
(and $x252))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e3:coord0:-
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x131) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x131))))
 (let (($x96 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x131) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x131))))
 (and $x96 $x101)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x185 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x176 (+ (/ 36056.0 15625.0) ?x175)))
 (or (and (< ?x185 ?x176) (< ?x176 (+ ?x93 (/ 1.0 2.0)))) (= ?x176 ?x185))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x71 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x79 (+ (/ 39051.0 15625.0) ?x211)))
 (or (and (< ?x71 ?x79) (< ?x79 (+ ?x128 (/ 1.0 2.0)))) (= ?x79 ?x71))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x14 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x15 (+ 0.0 ?x175)))
 (or (and (< ?x14 ?x15) (< ?x15 (+ ?x163 (/ 1.0 2.0)))) (= ?x15 ?x14))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x202 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x243 (+ 0.0 ?x211)))
 (or (and (< ?x202 ?x243) (< ?x243 (+ ?x191 (/ 1.0 2.0)))) (= ?x243 ?x202))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x62 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e2_k0))))))
(let (($x49 (> (- ?x62) ?x139)))
(let (($x24 (or $x49)))
(and $x24))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e3:coord1:+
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x131) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x131))))
 (let (($x96 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x131) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x131))))
 (and $x96 $x101)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x185 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x176 (+ (/ 36056.0 15625.0) ?x175)))
 (or (and (< ?x185 ?x176) (< ?x176 (+ ?x93 (/ 1.0 2.0)))) (= ?x176 ?x185))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x71 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x79 (+ (/ 39051.0 15625.0) ?x211)))
 (or (and (< ?x71 ?x79) (< ?x79 (+ ?x128 (/ 1.0 2.0)))) (= ?x79 ?x71))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x14 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x15 (+ 0.0 ?x175)))
 (or (and (< ?x14 ?x15) (< ?x15 (+ ?x163 (/ 1.0 2.0)))) (= ?x15 ?x14))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x202 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x243 (+ 0.0 ?x211)))
 (or (and (< ?x202 ?x243) (< ?x243 (+ ?x191 (/ 1.0 2.0)))) (= ?x243 ?x202))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x8 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e2_k1))))))
(let (($x145 (> ?x8 ?x139)))
(let (($x26 (or $x145)))
(and $x26))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:00:u1:e3:coord1:-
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
(declare-fun s0_e2_k0 () Int)
(declare-fun s0_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x131 (+ (* 1.0 eps) 0.0)))
 (let (($x101 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x131) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x131))))
 (let (($x96 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x131) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x131))))
 (and $x96 $x101)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x185 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x176 (+ (/ 36056.0 15625.0) ?x175)))
 (or (and (< ?x185 ?x176) (< ?x176 (+ ?x93 (/ 1.0 2.0)))) (= ?x176 ?x185))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x71 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x79 (+ (/ 39051.0 15625.0) ?x211)))
 (or (and (< ?x71 ?x79) (< ?x79 (+ ?x128 (/ 1.0 2.0)))) (= ?x79 ?x71))))))))
(assert
 (let ((?x163 (to_real s0_e2_k0)))
 (let ((?x14 (- ?x163 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x15 (+ 0.0 ?x175)))
 (or (and (< ?x14 ?x15) (< ?x15 (+ ?x163 (/ 1.0 2.0)))) (= ?x15 ?x14))))))))
(assert
 (let ((?x191 (to_real s0_e2_k1)))
 (let ((?x202 (- ?x191 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x211 (* (/ 1.0 4.0) ?x33)))
 (let ((?x243 (+ 0.0 ?x211)))
 (or (and (< ?x202 ?x243) (< ?x243 (+ ?x191 (/ 1.0 2.0)))) (= ?x243 ?x202))))))))
(assert
 (let (($x220 (and (and (>= s0_e2_k0 0) (<= s0_e2_k0 4)) (and (>= s0_e2_k1 0) (<= s0_e2_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159 $x220 $x220))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x8 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e2_k1))))))
(let (($x10 (> (- ?x8) ?x139)))
(let (($x107 (or $x10)))
(and $x107))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:blocked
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x86 (+ (* 1.0 eps) 0.0)))
 (let (($x140 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x86) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x86))))
 (let (($x151 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x86) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x86))))
 (and $x151 $x140)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x180 (+ (/ 18028.0 15625.0) ?x241)))
 (or (and (< ?x147 ?x180) (< ?x180 (+ ?x93 (/ 1.0 2.0)))) (= ?x180 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x57 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x204 (+ (/ 39051.0 31250.0) ?x254)))
 (or (and (< ?x57 ?x204) (< ?x204 (+ ?x128 (/ 1.0 2.0)))) (= ?x204 ?x57))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x44 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x193 (+ 0.0 ?x241)))
 (or (and (< ?x44 ?x193) (< ?x193 (+ ?x41 (/ 1.0 2.0)))) (= ?x193 ?x44))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x233 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x244 (+ 0.0 ?x254)))
 (or (and (< ?x233 ?x244) (< ?x244 (+ ?x210 (/ 1.0 2.0)))) (= ?x244 ?x233))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
(let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x89 (and $x159 $x270)))
(let (($x76 (not $x89)))
(and $x76))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:e0:coord0:+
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x86 (+ (* 1.0 eps) 0.0)))
 (let (($x140 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x86) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x86))))
 (let (($x151 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x86) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x86))))
 (and $x151 $x140)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x180 (+ (/ 18028.0 15625.0) ?x241)))
 (or (and (< ?x147 ?x180) (< ?x180 (+ ?x93 (/ 1.0 2.0)))) (= ?x180 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x57 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x204 (+ (/ 39051.0 31250.0) ?x254)))
 (or (and (< ?x57 ?x204) (< ?x204 (+ ?x128 (/ 1.0 2.0)))) (= ?x204 ?x57))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x44 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x193 (+ 0.0 ?x241)))
 (or (and (< ?x44 ?x193) (< ?x193 (+ ?x41 (/ 1.0 2.0)))) (= ?x193 ?x44))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x233 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x244 (+ 0.0 ?x254)))
 (or (and (< ?x233 ?x244) (< ?x244 (+ ?x210 (/ 1.0 2.0)))) (= ?x244 ?x233))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x270))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x221 (* (/ 1.0 2.0) xi0)))
(let ((?x222 (+ 0.0 ?x221)))
(let ((?x272 (+ ?x222 (/ 9014.0 78125.0))))
(let ((?x187 (* 1.0 (- ?x272 ?x157))))
(let (($x188 (> ?x187 ?x139)))
(let (($x23 (or $x188)))
(and $x23)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:e0:coord0:-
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x86 (+ (* 1.0 eps) 0.0)))
 (let (($x140 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x86) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x86))))
 (let (($x151 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x86) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x86))))
 (and $x151 $x140)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x180 (+ (/ 18028.0 15625.0) ?x241)))
 (or (and (< ?x147 ?x180) (< ?x180 (+ ?x93 (/ 1.0 2.0)))) (= ?x180 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x57 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x204 (+ (/ 39051.0 31250.0) ?x254)))
 (or (and (< ?x57 ?x204) (< ?x204 (+ ?x128 (/ 1.0 2.0)))) (= ?x204 ?x57))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x44 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x193 (+ 0.0 ?x241)))
 (or (and (< ?x44 ?x193) (< ?x193 (+ ?x41 (/ 1.0 2.0)))) (= ?x193 ?x44))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x233 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x244 (+ 0.0 ?x254)))
 (or (and (< ?x233 ?x244) (< ?x244 (+ ?x210 (/ 1.0 2.0)))) (= ?x244 ?x233))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x270))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x221 (* (/ 1.0 2.0) xi0)))
(let ((?x222 (+ 0.0 ?x221)))
(let ((?x272 (+ ?x222 (/ 9014.0 78125.0))))
(let ((?x187 (* 1.0 (- ?x272 ?x157))))
(let (($x215 (> (- ?x187) ?x139)))
(let (($x184 (or $x215)))
(and $x184)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:e0:coord1:+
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x86 (+ (* 1.0 eps) 0.0)))
 (let (($x140 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x86) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x86))))
 (let (($x151 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x86) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x86))))
 (and $x151 $x140)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x180 (+ (/ 18028.0 15625.0) ?x241)))
 (or (and (< ?x147 ?x180) (< ?x180 (+ ?x93 (/ 1.0 2.0)))) (= ?x180 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x57 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x204 (+ (/ 39051.0 31250.0) ?x254)))
 (or (and (< ?x57 ?x204) (< ?x204 (+ ?x128 (/ 1.0 2.0)))) (= ?x204 ?x57))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x44 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x193 (+ 0.0 ?x241)))
 (or (and (< ?x44 ?x193) (< ?x193 (+ ?x41 (/ 1.0 2.0)))) (= ?x193 ?x44))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x233 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x244 (+ 0.0 ?x254)))
 (or (and (< ?x233 ?x244) (< ?x244 (+ ?x210 (/ 1.0 2.0)))) (= ?x244 ?x233))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x270))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x225 (* (/ 1.0 4.0) xi1)))
(let ((?x226 (+ 0.0 ?x225)))
(let ((?x274 (+ ?x226 (/ 39051.0 312500.0))))
(let ((?x217 (* 1.0 (- ?x274 ?x158))))
(let (($x220 (> ?x217 ?x139)))
(let (($x179 (or $x220)))
(and $x179)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:e0:coord1:-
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x86 (+ (* 1.0 eps) 0.0)))
 (let (($x140 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x86) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x86))))
 (let (($x151 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x86) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x86))))
 (and $x151 $x140)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x180 (+ (/ 18028.0 15625.0) ?x241)))
 (or (and (< ?x147 ?x180) (< ?x180 (+ ?x93 (/ 1.0 2.0)))) (= ?x180 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x57 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x204 (+ (/ 39051.0 31250.0) ?x254)))
 (or (and (< ?x57 ?x204) (< ?x204 (+ ?x128 (/ 1.0 2.0)))) (= ?x204 ?x57))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x44 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x193 (+ 0.0 ?x241)))
 (or (and (< ?x44 ?x193) (< ?x193 (+ ?x41 (/ 1.0 2.0)))) (= ?x193 ?x44))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x233 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x244 (+ 0.0 ?x254)))
 (or (and (< ?x233 ?x244) (< ?x244 (+ ?x210 (/ 1.0 2.0)))) (= ?x244 ?x233))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x270))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x225 (* (/ 1.0 4.0) xi1)))
(let ((?x226 (+ 0.0 ?x225)))
(let ((?x274 (+ ?x226 (/ 39051.0 312500.0))))
(let ((?x217 (* 1.0 (- ?x274 ?x158))))
(let (($x218 (> (- ?x217) ?x139)))
(let (($x133 (or $x218)))
(and $x133)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:e1:coord0:+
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x86 (+ (* 1.0 eps) 0.0)))
 (let (($x140 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x86) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x86))))
 (let (($x151 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x86) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x86))))
 (and $x151 $x140)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x180 (+ (/ 18028.0 15625.0) ?x241)))
 (or (and (< ?x147 ?x180) (< ?x180 (+ ?x93 (/ 1.0 2.0)))) (= ?x180 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x57 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x204 (+ (/ 39051.0 31250.0) ?x254)))
 (or (and (< ?x57 ?x204) (< ?x204 (+ ?x128 (/ 1.0 2.0)))) (= ?x204 ?x57))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x44 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x193 (+ 0.0 ?x241)))
 (or (and (< ?x44 ?x193) (< ?x193 (+ ?x41 (/ 1.0 2.0)))) (= ?x193 ?x44))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x233 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x244 (+ 0.0 ?x254)))
 (or (and (< ?x233 ?x244) (< ?x244 (+ ?x210 (/ 1.0 2.0)))) (= ?x244 ?x233))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x270))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x39 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e1_k0))))))
(let (($x148 (> ?x39 ?x139)))
(let (($x21 (or $x148)))
(and $x21))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:e1:coord0:-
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x86 (+ (* 1.0 eps) 0.0)))
 (let (($x140 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x86) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x86))))
 (let (($x151 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x86) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x86))))
 (and $x151 $x140)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x180 (+ (/ 18028.0 15625.0) ?x241)))
 (or (and (< ?x147 ?x180) (< ?x180 (+ ?x93 (/ 1.0 2.0)))) (= ?x180 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x57 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x204 (+ (/ 39051.0 31250.0) ?x254)))
 (or (and (< ?x57 ?x204) (< ?x204 (+ ?x128 (/ 1.0 2.0)))) (= ?x204 ?x57))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x44 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x193 (+ 0.0 ?x241)))
 (or (and (< ?x44 ?x193) (< ?x193 (+ ?x41 (/ 1.0 2.0)))) (= ?x193 ?x44))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x233 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x244 (+ 0.0 ?x254)))
 (or (and (< ?x233 ?x244) (< ?x244 (+ ?x210 (/ 1.0 2.0)))) (= ?x244 ?x233))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x270))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x39 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e1_k0))))))
(let (($x179 (> (- ?x39) ?x139)))
(let (($x131 (or $x179)))
(and $x131))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:e1:coord1:+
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x86 (+ (* 1.0 eps) 0.0)))
 (let (($x140 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x86) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x86))))
 (let (($x151 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x86) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x86))))
 (and $x151 $x140)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x180 (+ (/ 18028.0 15625.0) ?x241)))
 (or (and (< ?x147 ?x180) (< ?x180 (+ ?x93 (/ 1.0 2.0)))) (= ?x180 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x57 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x204 (+ (/ 39051.0 31250.0) ?x254)))
 (or (and (< ?x57 ?x204) (< ?x204 (+ ?x128 (/ 1.0 2.0)))) (= ?x204 ?x57))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x44 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x193 (+ 0.0 ?x241)))
 (or (and (< ?x44 ?x193) (< ?x193 (+ ?x41 (/ 1.0 2.0)))) (= ?x193 ?x44))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x233 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x244 (+ 0.0 ?x254)))
 (or (and (< ?x233 ?x244) (< ?x244 (+ ?x210 (/ 1.0 2.0)))) (= ?x244 ?x233))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x270))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x95 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e1_k1))))))
(let (($x130 (> ?x95 ?x139)))
(let (($x101 (or $x130)))
(and $x101))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u0:e1:coord1:-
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x86 (+ (* 1.0 eps) 0.0)))
 (let (($x140 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x86) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x86))))
 (let (($x151 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x86) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x86))))
 (and $x151 $x140)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x180 (+ (/ 18028.0 15625.0) ?x241)))
 (or (and (< ?x147 ?x180) (< ?x180 (+ ?x93 (/ 1.0 2.0)))) (= ?x180 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x57 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x204 (+ (/ 39051.0 31250.0) ?x254)))
 (or (and (< ?x57 ?x204) (< ?x204 (+ ?x128 (/ 1.0 2.0)))) (= ?x204 ?x57))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x44 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x241 (* (/ 1.0 2.0) ?x31)))
 (let ((?x193 (+ 0.0 ?x241)))
 (or (and (< ?x44 ?x193) (< ?x193 (+ ?x41 (/ 1.0 2.0)))) (= ?x193 ?x44))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x233 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x254 (* (/ 1.0 4.0) ?x33)))
 (let ((?x244 (+ 0.0 ?x254)))
 (or (and (< ?x233 ?x244) (< ?x244 (+ ?x210 (/ 1.0 2.0)))) (= ?x244 ?x233))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x270))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x95 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e1_k1))))))
(let (($x181 (> (- ?x95) ?x139)))
(let (($x17 (or $x181)))
(and $x17))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:blocked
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x111 (+ (* 1.0 eps) 0.0)))
 (let (($x11 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x111) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x111))))
 (let (($x19 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x111) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x111))))
 (and $x19 $x11)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x252 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x26 (+ (/ 36056.0 15625.0) ?x58)))
 (or (and (< ?x252 ?x26) (< ?x26 (+ ?x93 (/ 1.0 2.0)))) (= ?x26 ?x252))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x45 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x247 (+ (/ 39051.0 15625.0) ?x68)))
 (or (and (< ?x45 ?x247) (< ?x247 (+ ?x128 (/ 1.0 2.0)))) (= ?x247 ?x45))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x81 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x201 (+ 0.0 ?x58)))
 (or (and (< ?x81 ?x201) (< ?x201 (+ ?x41 (/ 1.0 2.0)))) (= ?x201 ?x81))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x184 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x75 (+ 0.0 ?x68)))
 (or (and (< ?x184 ?x75) (< ?x75 (+ ?x210 (/ 1.0 2.0)))) (= ?x75 ?x184))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
(let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x89 (and $x159 $x270)))
(let (($x255 (not $x89)))
(and $x255))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:e0:coord0:+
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x111 (+ (* 1.0 eps) 0.0)))
 (let (($x11 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x111) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x111))))
 (let (($x19 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x111) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x111))))
 (and $x19 $x11)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x252 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x26 (+ (/ 36056.0 15625.0) ?x58)))
 (or (and (< ?x252 ?x26) (< ?x26 (+ ?x93 (/ 1.0 2.0)))) (= ?x26 ?x252))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x45 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x247 (+ (/ 39051.0 15625.0) ?x68)))
 (or (and (< ?x45 ?x247) (< ?x247 (+ ?x128 (/ 1.0 2.0)))) (= ?x247 ?x45))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x81 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x201 (+ 0.0 ?x58)))
 (or (and (< ?x81 ?x201) (< ?x201 (+ ?x41 (/ 1.0 2.0)))) (= ?x201 ?x81))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x184 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x75 (+ 0.0 ?x68)))
 (or (and (< ?x184 ?x75) (< ?x75 (+ ?x210 (/ 1.0 2.0)))) (= ?x75 ?x184))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x270))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x221 (* (/ 1.0 2.0) xi0)))
(let ((?x222 (+ 0.0 ?x221)))
(let ((?x49 (+ ?x222 (/ 18028.0 78125.0))))
(let ((?x162 (* 1.0 (- ?x49 ?x157))))
(let (($x166 (> ?x162 ?x139)))
(let (($x250 (or $x166)))
(and $x250)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:e0:coord0:-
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x111 (+ (* 1.0 eps) 0.0)))
 (let (($x11 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x111) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x111))))
 (let (($x19 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x111) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x111))))
 (and $x19 $x11)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x252 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x26 (+ (/ 36056.0 15625.0) ?x58)))
 (or (and (< ?x252 ?x26) (< ?x26 (+ ?x93 (/ 1.0 2.0)))) (= ?x26 ?x252))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x45 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x247 (+ (/ 39051.0 15625.0) ?x68)))
 (or (and (< ?x45 ?x247) (< ?x247 (+ ?x128 (/ 1.0 2.0)))) (= ?x247 ?x45))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x81 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x201 (+ 0.0 ?x58)))
 (or (and (< ?x81 ?x201) (< ?x201 (+ ?x41 (/ 1.0 2.0)))) (= ?x201 ?x81))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x184 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x75 (+ 0.0 ?x68)))
 (or (and (< ?x184 ?x75) (< ?x75 (+ ?x210 (/ 1.0 2.0)))) (= ?x75 ?x184))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x270))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x221 (* (/ 1.0 2.0) xi0)))
(let ((?x222 (+ 0.0 ?x221)))
(let ((?x49 (+ ?x222 (/ 18028.0 78125.0))))
(let ((?x162 (* 1.0 (- ?x49 ?x157))))
(let (($x197 (> (- ?x162) ?x139)))
(let (($x78 (or $x197)))
(and $x78)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:e0:coord1:+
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x111 (+ (* 1.0 eps) 0.0)))
 (let (($x11 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x111) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x111))))
 (let (($x19 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x111) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x111))))
 (and $x19 $x11)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x252 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x26 (+ (/ 36056.0 15625.0) ?x58)))
 (or (and (< ?x252 ?x26) (< ?x26 (+ ?x93 (/ 1.0 2.0)))) (= ?x26 ?x252))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x45 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x247 (+ (/ 39051.0 15625.0) ?x68)))
 (or (and (< ?x45 ?x247) (< ?x247 (+ ?x128 (/ 1.0 2.0)))) (= ?x247 ?x45))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x81 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x201 (+ 0.0 ?x58)))
 (or (and (< ?x81 ?x201) (< ?x201 (+ ?x41 (/ 1.0 2.0)))) (= ?x201 ?x81))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x184 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x75 (+ 0.0 ?x68)))
 (or (and (< ?x184 ?x75) (< ?x75 (+ ?x210 (/ 1.0 2.0)))) (= ?x75 ?x184))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x270))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x225 (* (/ 1.0 4.0) xi1)))
(let ((?x226 (+ 0.0 ?x225)))
(let ((?x258 (+ ?x226 (/ 39051.0 156250.0))))
(let ((?x85 (* 1.0 (- ?x258 ?x158))))
(let (($x43 (> ?x85 ?x139)))
(let (($x169 (or $x43)))
(and $x169)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:e0:coord1:-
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x111 (+ (* 1.0 eps) 0.0)))
 (let (($x11 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x111) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x111))))
 (let (($x19 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x111) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x111))))
 (and $x19 $x11)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x252 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x26 (+ (/ 36056.0 15625.0) ?x58)))
 (or (and (< ?x252 ?x26) (< ?x26 (+ ?x93 (/ 1.0 2.0)))) (= ?x26 ?x252))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x45 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x247 (+ (/ 39051.0 15625.0) ?x68)))
 (or (and (< ?x45 ?x247) (< ?x247 (+ ?x128 (/ 1.0 2.0)))) (= ?x247 ?x45))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x81 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x201 (+ 0.0 ?x58)))
 (or (and (< ?x81 ?x201) (< ?x201 (+ ?x41 (/ 1.0 2.0)))) (= ?x201 ?x81))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x184 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x75 (+ 0.0 ?x68)))
 (or (and (< ?x184 ?x75) (< ?x75 (+ ?x210 (/ 1.0 2.0)))) (= ?x75 ?x184))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x270))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x225 (* (/ 1.0 4.0) xi1)))
(let ((?x226 (+ 0.0 ?x225)))
(let ((?x258 (+ ?x226 (/ 39051.0 156250.0))))
(let ((?x85 (* 1.0 (- ?x258 ?x158))))
(let (($x71 (> (- ?x85) ?x139)))
(let (($x92 (or $x71)))
(and $x92)))))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:e1:coord0:+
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x111 (+ (* 1.0 eps) 0.0)))
 (let (($x11 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x111) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x111))))
 (let (($x19 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x111) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x111))))
 (and $x19 $x11)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x252 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x26 (+ (/ 36056.0 15625.0) ?x58)))
 (or (and (< ?x252 ?x26) (< ?x26 (+ ?x93 (/ 1.0 2.0)))) (= ?x26 ?x252))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x45 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x247 (+ (/ 39051.0 15625.0) ?x68)))
 (or (and (< ?x45 ?x247) (< ?x247 (+ ?x128 (/ 1.0 2.0)))) (= ?x247 ?x45))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x81 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x201 (+ 0.0 ?x58)))
 (or (and (< ?x81 ?x201) (< ?x201 (+ ?x41 (/ 1.0 2.0)))) (= ?x201 ?x81))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x184 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x75 (+ 0.0 ?x68)))
 (or (and (< ?x184 ?x75) (< ?x75 (+ ?x210 (/ 1.0 2.0)))) (= ?x75 ?x184))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x270))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x86 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e1_k0))))))
(let (($x170 (> ?x86 ?x139)))
(let (($x101 (or $x170)))
(and $x101))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:e1:coord0:-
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x111 (+ (* 1.0 eps) 0.0)))
 (let (($x11 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x111) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x111))))
 (let (($x19 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x111) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x111))))
 (and $x19 $x11)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x252 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x26 (+ (/ 36056.0 15625.0) ?x58)))
 (or (and (< ?x252 ?x26) (< ?x26 (+ ?x93 (/ 1.0 2.0)))) (= ?x26 ?x252))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x45 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x247 (+ (/ 39051.0 15625.0) ?x68)))
 (or (and (< ?x45 ?x247) (< ?x247 (+ ?x128 (/ 1.0 2.0)))) (= ?x247 ?x45))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x81 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x201 (+ 0.0 ?x58)))
 (or (and (< ?x81 ?x201) (< ?x201 (+ ?x41 (/ 1.0 2.0)))) (= ?x201 ?x81))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x184 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x75 (+ 0.0 ?x68)))
 (or (and (< ?x184 ?x75) (< ?x75 (+ ?x210 (/ 1.0 2.0)))) (= ?x75 ?x184))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x270))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x86 (* 1.0 (- (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) (to_real s0_e1_k0))))))
(let (($x169 (> (- ?x86) ?x139)))
(let (($x18 (or $x169)))
(and $x18))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:e1:coord1:+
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x111 (+ (* 1.0 eps) 0.0)))
 (let (($x11 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x111) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x111))))
 (let (($x19 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x111) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x111))))
 (and $x19 $x11)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x252 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x26 (+ (/ 36056.0 15625.0) ?x58)))
 (or (and (< ?x252 ?x26) (< ?x26 (+ ?x93 (/ 1.0 2.0)))) (= ?x26 ?x252))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x45 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x247 (+ (/ 39051.0 15625.0) ?x68)))
 (or (and (< ?x45 ?x247) (< ?x247 (+ ?x128 (/ 1.0 2.0)))) (= ?x247 ?x45))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x81 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x201 (+ 0.0 ?x58)))
 (or (and (< ?x81 ?x201) (< ?x201 (+ ?x41 (/ 1.0 2.0)))) (= ?x201 ?x81))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x184 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x75 (+ 0.0 ?x68)))
 (or (and (< ?x184 ?x75) (< ?x75 (+ ?x210 (/ 1.0 2.0)))) (= ?x75 ?x184))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x270))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x140 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e1_k1))))))
(let (($x223 (> ?x140 ?x139)))
(let (($x212 (or $x223)))
(and $x212))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:01:u1:e1:coord1:-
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
(declare-fun s0_e1_k0 () Int)
(declare-fun s0_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 4))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 4))
(assert
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x111 (+ (* 1.0 eps) 0.0)))
 (let (($x11 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x111) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x111))))
 (let (($x19 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x111) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x111))))
 (and $x19 $x11)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x252 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x26 (+ (/ 36056.0 15625.0) ?x58)))
 (or (and (< ?x252 ?x26) (< ?x26 (+ ?x93 (/ 1.0 2.0)))) (= ?x26 ?x252))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x45 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x247 (+ (/ 39051.0 15625.0) ?x68)))
 (or (and (< ?x45 ?x247) (< ?x247 (+ ?x128 (/ 1.0 2.0)))) (= ?x247 ?x45))))))))
(assert
 (let ((?x41 (to_real s0_e1_k0)))
 (let ((?x81 (- ?x41 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x58 (* (/ 1.0 2.0) ?x31)))
 (let ((?x201 (+ 0.0 ?x58)))
 (or (and (< ?x81 ?x201) (< ?x201 (+ ?x41 (/ 1.0 2.0)))) (= ?x201 ?x81))))))))
(assert
 (let ((?x210 (to_real s0_e1_k1)))
 (let ((?x184 (- ?x210 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x68 (* (/ 1.0 4.0) ?x33)))
 (let ((?x75 (+ 0.0 ?x68)))
 (or (and (< ?x184 ?x75) (< ?x75 (+ ?x210 (/ 1.0 2.0)))) (= ?x75 ?x184))))))))
(assert
 (let (($x270 (and (and (>= s0_e1_k0 0) (<= s0_e1_k0 4)) (and (>= s0_e1_k1 0) (<= s0_e1_k1 4)))))
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x270))))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x140 (* 1.0 (- (+ 0.0 (* (/ 1.0 4.0) xi1)) (* (/ 1.0 10.0) (to_real s0_e1_k1))))))
(let (($x120 (> (- ?x140) ?x139)))
(let (($x110 (or $x120)))
(and $x110))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:blocked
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x183 (+ (* 1.0 eps) 0.0)))
 (let (($x126 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x183) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x183))))
 (let (($x164 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x183) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x183))))
 (and $x164 $x126)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x129 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x240 (* (/ 1.0 2.0) ?x31)))
 (let ((?x8 (+ (/ 18028.0 15625.0) ?x240)))
 (or (and (< ?x129 ?x8) (< ?x8 (+ ?x93 (/ 1.0 2.0)))) (= ?x8 ?x129))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x132 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x167 (* (/ 1.0 4.0) ?x33)))
 (let ((?x200 (+ (/ 39051.0 31250.0) ?x167)))
 (or (and (< ?x132 ?x200) (< ?x200 (+ ?x128 (/ 1.0 2.0)))) (= ?x200 ?x132))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x109 (and $x159 $x159)))
(let (($x89 (not $x109)))
(and $x89)))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:e0:coord0:+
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x183 (+ (* 1.0 eps) 0.0)))
 (let (($x126 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x183) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x183))))
 (let (($x164 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x183) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x183))))
 (and $x164 $x126)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x129 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x240 (* (/ 1.0 2.0) ?x31)))
 (let ((?x8 (+ (/ 18028.0 15625.0) ?x240)))
 (or (and (< ?x129 ?x8) (< ?x8 (+ ?x93 (/ 1.0 2.0)))) (= ?x8 ?x129))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x132 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x167 (* (/ 1.0 4.0) ?x33)))
 (let ((?x200 (+ (/ 39051.0 31250.0) ?x167)))
 (or (and (< ?x132 ?x200) (< ?x200 (+ ?x128 (/ 1.0 2.0)))) (= ?x200 ?x132))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x235 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x64 (* 1.0 (- ?x235 ?x157))))
(let (($x54 (> ?x64 ?x139)))
(let (($x153 (or $x54)))
(and $x153)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:e0:coord0:-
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x183 (+ (* 1.0 eps) 0.0)))
 (let (($x126 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x183) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x183))))
 (let (($x164 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x183) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x183))))
 (and $x164 $x126)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x129 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x240 (* (/ 1.0 2.0) ?x31)))
 (let ((?x8 (+ (/ 18028.0 15625.0) ?x240)))
 (or (and (< ?x129 ?x8) (< ?x8 (+ ?x93 (/ 1.0 2.0)))) (= ?x8 ?x129))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x132 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x167 (* (/ 1.0 4.0) ?x33)))
 (let ((?x200 (+ (/ 39051.0 31250.0) ?x167)))
 (or (and (< ?x132 ?x200) (< ?x200 (+ ?x128 (/ 1.0 2.0)))) (= ?x200 ?x132))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x235 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x64 (* 1.0 (- ?x235 ?x157))))
(let (($x265 (> (- ?x64) ?x139)))
(let (($x151 (or $x265)))
(and $x151)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:e0:coord1:+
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x183 (+ (* 1.0 eps) 0.0)))
 (let (($x126 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x183) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x183))))
 (let (($x164 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x183) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x183))))
 (and $x164 $x126)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x129 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x240 (* (/ 1.0 2.0) ?x31)))
 (let ((?x8 (+ (/ 18028.0 15625.0) ?x240)))
 (or (and (< ?x129 ?x8) (< ?x8 (+ ?x93 (/ 1.0 2.0)))) (= ?x8 ?x129))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x132 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x167 (* (/ 1.0 4.0) ?x33)))
 (let ((?x200 (+ (/ 39051.0 31250.0) ?x167)))
 (or (and (< ?x132 ?x200) (< ?x200 (+ ?x128 (/ 1.0 2.0)))) (= ?x200 ?x132))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x127 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x267 (* 1.0 (- ?x127 ?x158))))
(let (($x270 (> ?x267 ?x139)))
(let (($x237 (or $x270)))
(and $x237)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:e0:coord1:-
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x183 (+ (* 1.0 eps) 0.0)))
 (let (($x126 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x183) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x183))))
 (let (($x164 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x183) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x183))))
 (and $x164 $x126)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x129 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x240 (* (/ 1.0 2.0) ?x31)))
 (let ((?x8 (+ (/ 18028.0 15625.0) ?x240)))
 (or (and (< ?x129 ?x8) (< ?x8 (+ ?x93 (/ 1.0 2.0)))) (= ?x8 ?x129))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x132 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x167 (* (/ 1.0 4.0) ?x33)))
 (let ((?x200 (+ (/ 39051.0 31250.0) ?x167)))
 (or (and (< ?x132 ?x200) (< ?x200 (+ ?x128 (/ 1.0 2.0)))) (= ?x200 ?x132))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x127 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x267 (* 1.0 (- ?x127 ?x158))))
(let (($x268 (> (- ?x267) ?x139)))
(let (($x262 (or $x268)))
(and $x262)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:e1:coord0:+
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x183 (+ (* 1.0 eps) 0.0)))
 (let (($x126 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x183) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x183))))
 (let (($x164 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x183) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x183))))
 (and $x164 $x126)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x129 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x240 (* (/ 1.0 2.0) ?x31)))
 (let ((?x8 (+ (/ 18028.0 15625.0) ?x240)))
 (or (and (< ?x129 ?x8) (< ?x8 (+ ?x93 (/ 1.0 2.0)))) (= ?x8 ?x129))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x132 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x167 (* (/ 1.0 4.0) ?x33)))
 (let ((?x200 (+ (/ 39051.0 31250.0) ?x167)))
 (or (and (< ?x132 ?x200) (< ?x200 (+ ?x128 (/ 1.0 2.0)))) (= ?x200 ?x132))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x235 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x64 (* 1.0 (- ?x235 ?x157))))
(let (($x54 (> ?x64 ?x139)))
(let (($x173 (or $x54)))
(and $x173)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:e1:coord0:-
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x183 (+ (* 1.0 eps) 0.0)))
 (let (($x126 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x183) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x183))))
 (let (($x164 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x183) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x183))))
 (and $x164 $x126)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x129 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x240 (* (/ 1.0 2.0) ?x31)))
 (let ((?x8 (+ (/ 18028.0 15625.0) ?x240)))
 (or (and (< ?x129 ?x8) (< ?x8 (+ ?x93 (/ 1.0 2.0)))) (= ?x8 ?x129))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x132 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x167 (* (/ 1.0 4.0) ?x33)))
 (let ((?x200 (+ (/ 39051.0 31250.0) ?x167)))
 (or (and (< ?x132 ?x200) (< ?x200 (+ ?x128 (/ 1.0 2.0)))) (= ?x200 ?x132))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x235 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x64 (* 1.0 (- ?x235 ?x157))))
(let (($x265 (> (- ?x64) ?x139)))
(let (($x210 (or $x265)))
(and $x210)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:e1:coord1:+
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x183 (+ (* 1.0 eps) 0.0)))
 (let (($x126 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x183) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x183))))
 (let (($x164 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x183) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x183))))
 (and $x164 $x126)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x129 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x240 (* (/ 1.0 2.0) ?x31)))
 (let ((?x8 (+ (/ 18028.0 15625.0) ?x240)))
 (or (and (< ?x129 ?x8) (< ?x8 (+ ?x93 (/ 1.0 2.0)))) (= ?x8 ?x129))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x132 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x167 (* (/ 1.0 4.0) ?x33)))
 (let ((?x200 (+ (/ 39051.0 31250.0) ?x167)))
 (or (and (< ?x132 ?x200) (< ?x200 (+ ?x128 (/ 1.0 2.0)))) (= ?x200 ?x132))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x127 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x267 (* 1.0 (- ?x127 ?x158))))
(let (($x270 (> ?x267 ?x139)))
(let (($x15 (or $x270)))
(and $x15)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u0:e1:coord1:-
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x183 (+ (* 1.0 eps) 0.0)))
 (let (($x126 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x183) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x183))))
 (let (($x164 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x183) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x183))))
 (and $x164 $x126)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x129 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x240 (* (/ 1.0 2.0) ?x31)))
 (let ((?x8 (+ (/ 18028.0 15625.0) ?x240)))
 (or (and (< ?x129 ?x8) (< ?x8 (+ ?x93 (/ 1.0 2.0)))) (= ?x8 ?x129))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x132 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x167 (* (/ 1.0 4.0) ?x33)))
 (let ((?x200 (+ (/ 39051.0 31250.0) ?x167)))
 (or (and (< ?x132 ?x200) (< ?x200 (+ ?x128 (/ 1.0 2.0)))) (= ?x200 ?x132))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x127 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x267 (* 1.0 (- ?x127 ?x158))))
(let (($x268 (> (- ?x267) ?x139)))
(let (($x66 (or $x268)))
(and $x66)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:blocked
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x248 (+ (* 1.0 eps) 0.0)))
 (let (($x247 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x248) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x248))))
 (let (($x25 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x248) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x248))))
 (and $x25 $x247)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x135 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x147 ?x135) (< ?x135 (+ ?x93 (/ 1.0 2.0)))) (= ?x135 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x269 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x238 (* (/ 1.0 4.0) ?x33)))
 (let ((?x213 (+ (/ 39051.0 15625.0) ?x238)))
 (or (and (< ?x269 ?x213) (< ?x213 (+ ?x128 (/ 1.0 2.0)))) (= ?x213 ?x269))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x109 (and $x159 $x159)))
(let (($x100 (not $x109)))
(and $x100)))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:e0:coord0:+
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x248 (+ (* 1.0 eps) 0.0)))
 (let (($x247 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x248) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x248))))
 (let (($x25 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x248) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x248))))
 (and $x25 $x247)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x135 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x147 ?x135) (< ?x135 (+ ?x93 (/ 1.0 2.0)))) (= ?x135 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x269 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x238 (* (/ 1.0 4.0) ?x33)))
 (let ((?x213 (+ (/ 39051.0 15625.0) ?x238)))
 (or (and (< ?x269 ?x213) (< ?x213 (+ ?x128 (/ 1.0 2.0)))) (= ?x213 ?x269))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x242 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x235 (* 1.0 (- ?x242 ?x157))))
(let (($x153 (> ?x235 ?x139)))
(let (($x75 (or $x153)))
(and $x75)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:e0:coord0:-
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x248 (+ (* 1.0 eps) 0.0)))
 (let (($x247 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x248) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x248))))
 (let (($x25 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x248) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x248))))
 (and $x25 $x247)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x135 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x147 ?x135) (< ?x135 (+ ?x93 (/ 1.0 2.0)))) (= ?x135 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x269 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x238 (* (/ 1.0 4.0) ?x33)))
 (let ((?x213 (+ (/ 39051.0 15625.0) ?x238)))
 (or (and (< ?x269 ?x213) (< ?x213 (+ ?x128 (/ 1.0 2.0)))) (= ?x213 ?x269))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x242 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x235 (* 1.0 (- ?x242 ?x157))))
(let (($x254 (> (- ?x235) ?x139)))
(let (($x99 (or $x254)))
(and $x99)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:e0:coord1:+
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x248 (+ (* 1.0 eps) 0.0)))
 (let (($x247 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x248) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x248))))
 (let (($x25 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x248) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x248))))
 (and $x25 $x247)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x135 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x147 ?x135) (< ?x135 (+ ?x93 (/ 1.0 2.0)))) (= ?x135 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x269 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x238 (* (/ 1.0 4.0) ?x33)))
 (let ((?x213 (+ (/ 39051.0 15625.0) ?x238)))
 (or (and (< ?x269 ?x213) (< ?x213 (+ ?x128 (/ 1.0 2.0)))) (= ?x213 ?x269))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x29 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x63 (* 1.0 (- ?x29 ?x158))))
(let (($x47 (> ?x63 ?x139)))
(let (($x161 (or $x47)))
(and $x161)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:e0:coord1:-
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x248 (+ (* 1.0 eps) 0.0)))
 (let (($x247 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x248) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x248))))
 (let (($x25 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x248) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x248))))
 (and $x25 $x247)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x135 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x147 ?x135) (< ?x135 (+ ?x93 (/ 1.0 2.0)))) (= ?x135 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x269 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x238 (* (/ 1.0 4.0) ?x33)))
 (let ((?x213 (+ (/ 39051.0 15625.0) ?x238)))
 (or (and (< ?x269 ?x213) (< ?x213 (+ ?x128 (/ 1.0 2.0)))) (= ?x213 ?x269))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x29 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x63 (* 1.0 (- ?x29 ?x158))))
(let (($x96 (> (- ?x63) ?x139)))
(let (($x48 (or $x96)))
(and $x48)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:e1:coord0:+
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x248 (+ (* 1.0 eps) 0.0)))
 (let (($x247 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x248) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x248))))
 (let (($x25 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x248) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x248))))
 (and $x25 $x247)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x135 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x147 ?x135) (< ?x135 (+ ?x93 (/ 1.0 2.0)))) (= ?x135 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x269 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x238 (* (/ 1.0 4.0) ?x33)))
 (let ((?x213 (+ (/ 39051.0 15625.0) ?x238)))
 (or (and (< ?x269 ?x213) (< ?x213 (+ ?x128 (/ 1.0 2.0)))) (= ?x213 ?x269))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x242 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x235 (* 1.0 (- ?x242 ?x157))))
(let (($x153 (> ?x235 ?x139)))
(let (($x172 (or $x153)))
(and $x172)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:e1:coord0:-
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x248 (+ (* 1.0 eps) 0.0)))
 (let (($x247 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x248) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x248))))
 (let (($x25 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x248) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x248))))
 (and $x25 $x247)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x135 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x147 ?x135) (< ?x135 (+ ?x93 (/ 1.0 2.0)))) (= ?x135 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x269 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x238 (* (/ 1.0 4.0) ?x33)))
 (let ((?x213 (+ (/ 39051.0 15625.0) ?x238)))
 (or (and (< ?x269 ?x213) (< ?x213 (+ ?x128 (/ 1.0 2.0)))) (= ?x213 ?x269))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x242 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x235 (* 1.0 (- ?x242 ?x157))))
(let (($x254 (> (- ?x235) ?x139)))
(let (($x191 (or $x254)))
(and $x191)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:e1:coord1:+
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x248 (+ (* 1.0 eps) 0.0)))
 (let (($x247 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x248) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x248))))
 (let (($x25 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x248) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x248))))
 (and $x25 $x247)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x135 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x147 ?x135) (< ?x135 (+ ?x93 (/ 1.0 2.0)))) (= ?x135 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x269 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x238 (* (/ 1.0 4.0) ?x33)))
 (let ((?x213 (+ (/ 39051.0 15625.0) ?x238)))
 (or (and (< ?x269 ?x213) (< ?x213 (+ ?x128 (/ 1.0 2.0)))) (= ?x213 ?x269))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x29 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x63 (* 1.0 (- ?x29 ?x158))))
(let (($x47 (> ?x63 ?x139)))
(let (($x66 (or $x47)))
(and $x66)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:10:u1:e1:coord1:-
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x248 (+ (* 1.0 eps) 0.0)))
 (let (($x247 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x248) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x248))))
 (let (($x25 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x248) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x248))))
 (and $x25 $x247)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x147 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x91 (* (/ 1.0 2.0) ?x31)))
 (let ((?x135 (+ (/ 36056.0 15625.0) ?x91)))
 (or (and (< ?x147 ?x135) (< ?x135 (+ ?x93 (/ 1.0 2.0)))) (= ?x135 ?x147))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x269 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x238 (* (/ 1.0 4.0) ?x33)))
 (let ((?x213 (+ (/ 39051.0 15625.0) ?x238)))
 (or (and (< ?x269 ?x213) (< ?x213 (+ ?x128 (/ 1.0 2.0)))) (= ?x213 ?x269))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159 $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x29 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x63 (* 1.0 (- ?x29 ?x158))))
(let (($x96 (> (- ?x63) ?x139)))
(let (($x127 (or $x96)))
(and $x127)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u0:blocked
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x94 (+ (* 1.0 eps) 0.0)))
 (let (($x141 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x94) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x94))))
 (let (($x126 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x94) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x94))))
 (and $x126 $x141)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x236 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x105 (* (/ 1.0 2.0) ?x31)))
 (let ((?x257 (+ (/ 18028.0 15625.0) ?x105)))
 (or (and (< ?x236 ?x257) (< ?x257 (+ ?x93 (/ 1.0 2.0)))) (= ?x257 ?x236))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x75 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x102 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ (/ 39051.0 31250.0) ?x102)))
 (or (and (< ?x75 ?x234) (< ?x234 (+ ?x128 (/ 1.0 2.0)))) (= ?x234 ?x75))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x106 (and $x159)))
(let (($x109 (not $x106)))
(and $x109)))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u0:e0:coord0:+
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x94 (+ (* 1.0 eps) 0.0)))
 (let (($x141 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x94) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x94))))
 (let (($x126 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x94) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x94))))
 (and $x126 $x141)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x236 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x105 (* (/ 1.0 2.0) ?x31)))
 (let ((?x257 (+ (/ 18028.0 15625.0) ?x105)))
 (or (and (< ?x236 ?x257) (< ?x257 (+ ?x93 (/ 1.0 2.0)))) (= ?x257 ?x236))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x75 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x102 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ (/ 39051.0 31250.0) ?x102)))
 (or (and (< ?x75 ?x234) (< ?x234 (+ ?x128 (/ 1.0 2.0)))) (= ?x234 ?x75))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x28 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x242 (* 1.0 (- ?x28 ?x157))))
(let (($x120 (> ?x242 ?x139)))
(let (($x239 (or $x120)))
(and $x239)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u0:e0:coord0:-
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x94 (+ (* 1.0 eps) 0.0)))
 (let (($x141 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x94) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x94))))
 (let (($x126 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x94) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x94))))
 (and $x126 $x141)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x236 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x105 (* (/ 1.0 2.0) ?x31)))
 (let ((?x257 (+ (/ 18028.0 15625.0) ?x105)))
 (or (and (< ?x236 ?x257) (< ?x257 (+ ?x93 (/ 1.0 2.0)))) (= ?x257 ?x236))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x75 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x102 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ (/ 39051.0 31250.0) ?x102)))
 (or (and (< ?x75 ?x234) (< ?x234 (+ ?x128 (/ 1.0 2.0)))) (= ?x234 ?x75))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x28 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x242 (* 1.0 (- ?x28 ?x157))))
(let (($x219 (> (- ?x242) ?x139)))
(let (($x262 (or $x219)))
(and $x262)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u0:e0:coord1:+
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x94 (+ (* 1.0 eps) 0.0)))
 (let (($x141 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x94) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x94))))
 (let (($x126 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x94) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x94))))
 (and $x126 $x141)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x236 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x105 (* (/ 1.0 2.0) ?x31)))
 (let ((?x257 (+ (/ 18028.0 15625.0) ?x105)))
 (or (and (< ?x236 ?x257) (< ?x257 (+ ?x93 (/ 1.0 2.0)))) (= ?x257 ?x236))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x75 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x102 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ (/ 39051.0 31250.0) ?x102)))
 (or (and (< ?x75 ?x234) (< ?x234 (+ ?x128 (/ 1.0 2.0)))) (= ?x234 ?x75))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x270 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x210 (* 1.0 (- ?x270 ?x158))))
(let (($x59 (> ?x210 ?x139)))
(let (($x104 (or $x59)))
(and $x104)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u0:e0:coord1:-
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x94 (+ (* 1.0 eps) 0.0)))
 (let (($x141 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x94) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x94))))
 (let (($x126 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x94) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x94))))
 (and $x126 $x141)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x236 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x105 (* (/ 1.0 2.0) ?x31)))
 (let ((?x257 (+ (/ 18028.0 15625.0) ?x105)))
 (or (and (< ?x236 ?x257) (< ?x257 (+ ?x93 (/ 1.0 2.0)))) (= ?x257 ?x236))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x75 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x102 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ (/ 39051.0 31250.0) ?x102)))
 (or (and (< ?x75 ?x234) (< ?x234 (+ ?x128 (/ 1.0 2.0)))) (= ?x234 ?x75))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x270 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x210 (* 1.0 (- ?x270 ?x158))))
(let (($x167 (> (- ?x210) ?x139)))
(let (($x268 (or $x167)))
(and $x268)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u1:blocked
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x26 (+ (* 1.0 eps) 0.0)))
 (let (($x183 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x26) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x26))))
 (let (($x247 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x26) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x26))))
 (and $x247 $x183)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x180 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x60 (* (/ 1.0 2.0) ?x31)))
 (let ((?x23 (+ (/ 36056.0 15625.0) ?x60)))
 (or (and (< ?x180 ?x23) (< ?x23 (+ ?x93 (/ 1.0 2.0)))) (= ?x23 ?x180))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x224 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x251 (* (/ 1.0 4.0) ?x33)))
 (let ((?x20 (+ (/ 39051.0 15625.0) ?x251)))
 (or (and (< ?x224 ?x20) (< ?x20 (+ ?x128 (/ 1.0 2.0)))) (= ?x20 ?x224))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
(let (($x106 (and $x159)))
(let (($x227 (not $x106)))
(and $x227)))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u1:e0:coord0:+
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x26 (+ (* 1.0 eps) 0.0)))
 (let (($x183 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x26) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x26))))
 (let (($x247 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x26) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x26))))
 (and $x247 $x183)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x180 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x60 (* (/ 1.0 2.0) ?x31)))
 (let ((?x23 (+ (/ 36056.0 15625.0) ?x60)))
 (or (and (< ?x180 ?x23) (< ?x23 (+ ?x93 (/ 1.0 2.0)))) (= ?x23 ?x180))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x224 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x251 (* (/ 1.0 4.0) ?x33)))
 (let ((?x20 (+ (/ 39051.0 15625.0) ?x251)))
 (or (and (< ?x224 ?x20) (< ?x20 (+ ?x128 (/ 1.0 2.0)))) (= ?x20 ?x224))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x171 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x28 (* 1.0 (- ?x171 ?x157))))
(let (($x14 (> ?x28 ?x139)))
(let (($x10 (or $x14)))
(and $x10)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u1:e0:coord0:-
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x26 (+ (* 1.0 eps) 0.0)))
 (let (($x183 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x26) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x26))))
 (let (($x247 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x26) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x26))))
 (and $x247 $x183)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x180 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x60 (* (/ 1.0 2.0) ?x31)))
 (let ((?x23 (+ (/ 36056.0 15625.0) ?x60)))
 (or (and (< ?x180 ?x23) (< ?x23 (+ ?x93 (/ 1.0 2.0)))) (= ?x23 ?x180))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x224 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x251 (* (/ 1.0 4.0) ?x33)))
 (let ((?x20 (+ (/ 39051.0 15625.0) ?x251)))
 (or (and (< ?x224 ?x20) (< ?x20 (+ ?x128 (/ 1.0 2.0)))) (= ?x20 ?x224))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x93 (to_real s0_e0_k0)))
(let ((?x157 (* (/ 1.0 10.0) ?x93)))
(let ((?x171 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x28 (* 1.0 (- ?x171 ?x157))))
(let (($x29 (> (- ?x28) ?x139)))
(let (($x240 (or $x29)))
(and $x240)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u1:e0:coord1:+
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x26 (+ (* 1.0 eps) 0.0)))
 (let (($x183 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x26) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x26))))
 (let (($x247 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x26) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x26))))
 (and $x247 $x183)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x180 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x60 (* (/ 1.0 2.0) ?x31)))
 (let ((?x23 (+ (/ 36056.0 15625.0) ?x60)))
 (or (and (< ?x180 ?x23) (< ?x23 (+ ?x93 (/ 1.0 2.0)))) (= ?x23 ?x180))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x224 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x251 (* (/ 1.0 4.0) ?x33)))
 (let ((?x20 (+ (/ 39051.0 15625.0) ?x251)))
 (or (and (< ?x224 ?x20) (< ?x20 (+ ?x128 (/ 1.0 2.0)))) (= ?x20 ?x224))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x47 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x264 (* 1.0 (- ?x47 ?x158))))
(let (($x243 (> ?x264 ?x139)))
(let (($x267 (or $x243)))
(and $x267)))))))))
(check-sat)

(reset)
; relcheck query o.acsr.step:11:u1:e0:coord1:-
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
 (<= (/ 1.0 20.0) eps))
(assert
 (let ((?x26 (+ (* 1.0 eps) 0.0)))
 (let (($x183 (and (<= (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1)))) ?x26) (<= (- (* 1.0 (- xi1 (* (/ 1.0 10.0) (to_real c_k1))))) ?x26))))
 (let (($x247 (and (<= (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0)))) ?x26) (<= (- (* 1.0 (- xi0 (* (/ 1.0 10.0) (to_real c_k0))))) ?x26))))
 (and $x247 $x183)))))
(assert
 (let ((?x93 (to_real s0_e0_k0)))
 (let ((?x180 (- ?x93 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x60 (* (/ 1.0 2.0) ?x31)))
 (let ((?x23 (+ (/ 36056.0 15625.0) ?x60)))
 (or (and (< ?x180 ?x23) (< ?x23 (+ ?x93 (/ 1.0 2.0)))) (= ?x23 ?x180))))))))
(assert
 (let ((?x128 (to_real s0_e0_k1)))
 (let ((?x224 (- ?x128 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x251 (* (/ 1.0 4.0) ?x33)))
 (let ((?x20 (+ (/ 39051.0 15625.0) ?x251)))
 (or (and (< ?x224 ?x20) (< ?x20 (+ ?x128 (/ 1.0 2.0)))) (= ?x20 ?x224))))))))
(assert
 (let (($x159 (and (and (>= s0_e0_k0 0) (<= s0_e0_k0 4)) (and (>= s0_e0_k1 0) (<= s0_e0_k1 4)))))
 (and $x159)))
(assert
 (let ((?x139 (+ (* 1.0 (+ (+ (/ 1.0 20.0) (* (/ 1.0 2.0) eps)) (* 0.0 0.0))) 0.0)))
(let ((?x128 (to_real s0_e0_k1)))
(let ((?x158 (* (/ 1.0 10.0) ?x128)))
(let ((?x47 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x264 (* 1.0 (- ?x47 ?x158))))
(let (($x269 (> (- ?x264) ?x139)))
(let (($x233 (or $x269)))
(and $x233)))))))))
(check-sat)

