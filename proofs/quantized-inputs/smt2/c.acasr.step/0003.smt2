; relcheck query c.acasr.step:run:u3:all
; expected status: unsat
; mode run, abstract input ['3/100'], piece all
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
 (let ((?x71 (/ 1.0 200.0)))
 (>= eps ?x71)))
(assert
 (let ((?x48 (+ (* 1.0 eps) 0.0)))
 (let (($x59 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x48)))
 (let ((?x34 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))))
 (let (($x52 (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x48)))
 (let ((?x47 (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))))
 (and (and (<= ?x47 ?x48) $x52) (and (<= ?x34 ?x48) $x59))))))))
(assert
 (let ((?x63 (/ 1.0 2.0)))
 (let ((?x35 (to_real s_e0_k0)))
 (let ((?x64 (- ?x35 ?x63)))
 (let ((?x56 (+ (* ?x63 (to_real c_k0)) (* (/ 1.0 10.0) (to_real c_k1)) 3.0)))
 (or (and (< ?x64 ?x56) (< ?x56 (+ ?x35 ?x63))) (= ?x56 ?x64)))))))
(assert
 (let ((?x63 (/ 1.0 2.0)))
 (let ((?x41 (to_real s_e0_k1)))
 (let ((?x42 (- ?x41 ?x63)))
 (let ((?x60 (+ (* (/ 2.0 5.0) (to_real c_k1)) (/ 3.0 2.0))))
 (or (and (< ?x42 ?x60) (< ?x60 (+ ?x41 ?x63))) (= ?x60 ?x42)))))))
(assert
 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30))))
(assert
 (let ((?x95 (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 3.0 5.0) eps)))))
(let ((?x102 (+ ?x95 0.0)))
(let ((?x117 (- (* (/ 1.0 100.0) (to_real s_e0_k1)) (+ (* (/ 2.0 5.0) xi1) (/ 3.0 200.0)))))
(let ((?x109 (* 1.0 ?x117)))
(let ((?x168 (+ (+ (* (/ 1.0 2.0) xi0) (* (/ 1.0 10.0) xi1)) (/ 3.0 100.0))))
(let ((?x88 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e0_k0)) ?x168))))
(let (($x127 (and (and (<= ?x88 ?x102) (<= (- ?x88) ?x102)) (and (<= ?x109 ?x102) (<= (- ?x109) ?x102)))))
(let (($x161 (and (and (>= s_e0_k0 0) (<= s_e0_k0 30)) (and (>= s_e0_k1 0) (<= s_e0_k1 30)))))
(or (not $x161) (not $x127)))))))))))
(check-sat)
