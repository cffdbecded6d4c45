; relcheck query c.acasr.step:run:u6:e0:coord0:-
; expected status: unsat
; mode run, abstract input ['3/50'], piece e0:coord0:-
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x72 (+ (* 1.0 eps) 0.0)))
 (let (($x18 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x72) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x72))))
 (let (($x50 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x72) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x72))))
 (and $x50 $x18)))))
(assert
 (let ((?x93 (to_real s_e0_k0)))
 (let ((?x118 (- ?x93 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x114 (* (/ 1.0 10.0) ?x33)))
 (let ((?x185 (+ (+ 6.0 (* (/ 1.0 2.0) (to_real c_k0))) ?x114)))
 (or (and (< ?x118 ?x185) (< ?x185 (+ ?x93 (/ 1.0 2.0)))) (= ?x185 ?x118))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x65 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x62 (* (/ 2.0 5.0) ?x33)))
 (let ((?x20 (+ 3.0 ?x62)))
 (or (and (< ?x65 ?x20) (< ?x20 (+ ?x126 (/ 1.0 2.0)))) (= ?x20 ?x65))))))))
(assert
 (let (($x155 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
 (and $x155)))
(assert
 (let ((?x79 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps))) 0.0)))
(let ((?x191 (+ (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (* (/ 1.0 10.0) xi1)) (/ 3.0 50.0))))
(let ((?x93 (to_real s_e0_k0)))
(let ((?x153 (* (/ 1.0 100.0) ?x93)))
(let ((?x190 (* 1.0 (- ?x153 ?x191))))
(let (($x162 (> (- ?x190) ?x79)))
(let (($x100 (or $x162)))
(and $x100)))))))))
(check-sat)
