; relcheck query c.acasr.step:00:u0:e0:coord0:+
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e0:coord0:+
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x92 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x162 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x160 (+ 0.0 ?x89)))
 (or (and (< ?x162 ?x160) (< ?x160 (+ ?x161 (/ 1.0 2.0)))) (= ?x160 ?x162))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x188 (+ 0.0 ?x124)))
 (or (and (< ?x190 ?x188) (< ?x188 (+ ?x189 (/ 1.0 2.0)))) (= ?x188 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x223 (* (/ 1.0 2.0) xi0)))
(let ((?x224 (+ 0.0 ?x223)))
(let ((?x226 (+ ?x224 (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x200 (* 1.0 (- ?x155 ?x226))))
(let (($x74 (> ?x200 ?x198)))
(let (($x136 (or $x74)))
(and $x136)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e0:coord0:-
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e0:coord0:-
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x92 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x162 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x160 (+ 0.0 ?x89)))
 (or (and (< ?x162 ?x160) (< ?x160 (+ ?x161 (/ 1.0 2.0)))) (= ?x160 ?x162))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x188 (+ 0.0 ?x124)))
 (or (and (< ?x190 ?x188) (< ?x188 (+ ?x189 (/ 1.0 2.0)))) (= ?x188 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x223 (* (/ 1.0 2.0) xi0)))
(let ((?x224 (+ 0.0 ?x223)))
(let ((?x226 (+ ?x224 (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x200 (* 1.0 (- ?x155 ?x226))))
(let (($x206 (> (- ?x200) ?x198)))
(let (($x133 (or $x206)))
(and $x133)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e0:coord1:+
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e0:coord1:+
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x92 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x162 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x160 (+ 0.0 ?x89)))
 (or (and (< ?x162 ?x160) (< ?x160 (+ ?x161 (/ 1.0 2.0)))) (= ?x160 ?x162))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x188 (+ 0.0 ?x124)))
 (or (and (< ?x190 ?x188) (< ?x188 (+ ?x189 (/ 1.0 2.0)))) (= ?x188 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x227 (* (/ 1.0 4.0) xi1)))
(let ((?x228 (+ 0.0 ?x227)))
(let ((?x230 (+ ?x228 (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x102 (* 1.0 (- ?x156 ?x230))))
(let (($x103 (> ?x102 ?x198)))
(let (($x179 (or $x103)))
(and $x179)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e0:coord1:-
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e0:coord1:-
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x92 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x162 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x160 (+ 0.0 ?x89)))
 (or (and (< ?x162 ?x160) (< ?x160 (+ ?x161 (/ 1.0 2.0)))) (= ?x160 ?x162))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x188 (+ 0.0 ?x124)))
 (or (and (< ?x190 ?x188) (< ?x188 (+ ?x189 (/ 1.0 2.0)))) (= ?x188 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x227 (* (/ 1.0 4.0) xi1)))
(let ((?x228 (+ 0.0 ?x227)))
(let ((?x230 (+ ?x228 (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x102 (* 1.0 (- ?x156 ?x230))))
(let (($x135 (> (- ?x102) ?x198)))
(let (($x111 (or $x135)))
(and $x111)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e1:coord0:+
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e1:coord0:+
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x92 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x162 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x160 (+ 0.0 ?x89)))
 (or (and (< ?x162 ?x160) (< ?x160 (+ ?x161 (/ 1.0 2.0)))) (= ?x160 ?x162))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x188 (+ 0.0 ?x124)))
 (or (and (< ?x190 ?x188) (< ?x188 (+ ?x189 (/ 1.0 2.0)))) (= ?x188 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x223 (* (/ 1.0 2.0) xi0)))
(let ((?x224 (+ 0.0 ?x223)))
(let ((?x226 (+ ?x224 (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x200 (* 1.0 (- ?x155 ?x226))))
(let (($x74 (> ?x200 ?x198)))
(let (($x111 (or $x74)))
(and $x111)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e1:coord0:-
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e1:coord0:-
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x92 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x162 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x160 (+ 0.0 ?x89)))
 (or (and (< ?x162 ?x160) (< ?x160 (+ ?x161 (/ 1.0 2.0)))) (= ?x160 ?x162))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x188 (+ 0.0 ?x124)))
 (or (and (< ?x190 ?x188) (< ?x188 (+ ?x189 (/ 1.0 2.0)))) (= ?x188 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x223 (* (/ 1.0 2.0) xi0)))
(let ((?x224 (+ 0.0 ?x223)))
(let ((?x226 (+ ?x224 (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x200 (* 1.0 (- ?x155 ?x226))))
(let (($x206 (> (- ?x200) ?x198)))
(let (($x112 (or $x206)))
(and $x112)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e1:coord1:+
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e1:coord1:+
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x92 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x162 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x160 (+ 0.0 ?x89)))
 (or (and (< ?x162 ?x160) (< ?x160 (+ ?x161 (/ 1.0 2.0)))) (= ?x160 ?x162))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x188 (+ 0.0 ?x124)))
 (or (and (< ?x190 ?x188) (< ?x188 (+ ?x189 (/ 1.0 2.0)))) (= ?x188 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x227 (* (/ 1.0 4.0) xi1)))
(let ((?x228 (+ 0.0 ?x227)))
(let ((?x230 (+ ?x228 (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x102 (* 1.0 (- ?x156 ?x230))))
(let (($x103 (> ?x102 ?x198)))
(let (($x110 (or $x103)))
(and $x110)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e1:coord1:-
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e1:coord1:-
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x92 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x162 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x160 (+ 0.0 ?x89)))
 (or (and (< ?x162 ?x160) (< ?x160 (+ ?x161 (/ 1.0 2.0)))) (= ?x160 ?x162))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x188 (+ 0.0 ?x124)))
 (or (and (< ?x190 ?x188) (< ?x188 (+ ?x189 (/ 1.0 2.0)))) (= ?x188 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x227 (* (/ 1.0 4.0) xi1)))
(let ((?x228 (+ 0.0 ?x227)))
(let ((?x230 (+ ?x228 (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x102 (* 1.0 (- ?x156 ?x230))))
(let (($x135 (> (- ?x102) ?x198)))
(let (($x136 (or $x135)))
(and $x136)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e2:coord0:+
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e2:coord0:+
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x92 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x162 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x160 (+ 0.0 ?x89)))
 (or (and (< ?x162 ?x160) (< ?x160 (+ ?x161 (/ 1.0 2.0)))) (= ?x160 ?x162))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x188 (+ 0.0 ?x124)))
 (or (and (< ?x190 ?x188) (< ?x188 (+ ?x189 (/ 1.0 2.0)))) (= ?x188 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x110 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x232 (> ?x110 ?x198)))
(let (($x98 (or $x232)))
(and $x98))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e2:coord0:-
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e2:coord0:-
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x92 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x162 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x160 (+ 0.0 ?x89)))
 (or (and (< ?x162 ?x160) (< ?x160 (+ ?x161 (/ 1.0 2.0)))) (= ?x160 ?x162))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x188 (+ 0.0 ?x124)))
 (or (and (< ?x190 ?x188) (< ?x188 (+ ?x189 (/ 1.0 2.0)))) (= ?x188 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x110 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x170 (> (- ?x110) ?x198)))
(let (($x65 (or $x170)))
(and $x65))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e2:coord1:+
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e2:coord1:+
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x92 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x162 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x160 (+ 0.0 ?x89)))
 (or (and (< ?x162 ?x160) (< ?x160 (+ ?x161 (/ 1.0 2.0)))) (= ?x160 ?x162))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x188 (+ 0.0 ?x124)))
 (or (and (< ?x190 ?x188) (< ?x188 (+ ?x189 (/ 1.0 2.0)))) (= ?x188 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x177 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x64 (> ?x177 ?x198)))
(let (($x196 (or $x64)))
(and $x196))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e2:coord1:-
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e2:coord1:-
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x92 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x162 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x160 (+ 0.0 ?x89)))
 (or (and (< ?x162 ?x160) (< ?x160 (+ ?x161 (/ 1.0 2.0)))) (= ?x160 ?x162))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x188 (+ 0.0 ?x124)))
 (or (and (< ?x190 ?x188) (< ?x188 (+ ?x189 (/ 1.0 2.0)))) (= ?x188 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x177 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x112 (> (- ?x177) ?x198)))
(let (($x111 (or $x112)))
(and $x111))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e3:coord0:+
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e3:coord0:+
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x92 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x162 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x160 (+ 0.0 ?x89)))
 (or (and (< ?x162 ?x160) (< ?x160 (+ ?x161 (/ 1.0 2.0)))) (= ?x160 ?x162))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x188 (+ 0.0 ?x124)))
 (or (and (< ?x190 ?x188) (< ?x188 (+ ?x189 (/ 1.0 2.0)))) (= ?x188 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x110 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x232 (> ?x110 ?x198)))
(let (($x111 (or $x232)))
(and $x111))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e3:coord0:-
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e3:coord0:-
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x92 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x162 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x160 (+ 0.0 ?x89)))
 (or (and (< ?x162 ?x160) (< ?x160 (+ ?x161 (/ 1.0 2.0)))) (= ?x160 ?x162))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x188 (+ 0.0 ?x124)))
 (or (and (< ?x190 ?x188) (< ?x188 (+ ?x189 (/ 1.0 2.0)))) (= ?x188 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x110 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x170 (> (- ?x110) ?x198)))
(let (($x133 (or $x170)))
(and $x133))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e3:coord1:+
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e3:coord1:+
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x92 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x162 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x160 (+ 0.0 ?x89)))
 (or (and (< ?x162 ?x160) (< ?x160 (+ ?x161 (/ 1.0 2.0)))) (= ?x160 ?x162))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x188 (+ 0.0 ?x124)))
 (or (and (< ?x190 ?x188) (< ?x188 (+ ?x189 (/ 1.0 2.0)))) (= ?x188 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x177 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x64 (> ?x177 ?x198)))
(let (($x237 (or $x64)))
(and $x237))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u0:e3:coord1:-
; expected status: unsat
; mode 00, abstract input ['4/125'], piece e3:coord1:-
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x44 (+ (* 1.0 eps) 0.0)))
 (let (($x56 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x44))))
 (let (($x52 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x44) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x44))))
 (and $x52 $x56)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x92 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x90 (+ (/ 36056.0 3125.0) ?x89)))
 (or (and (< ?x92 ?x90) (< ?x90 (+ ?x91 (/ 1.0 2.0)))) (= ?x90 ?x92))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x127 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x125 (+ (/ 39051.0 3125.0) ?x124)))
 (or (and (< ?x127 ?x125) (< ?x125 (+ ?x126 (/ 1.0 2.0)))) (= ?x125 ?x127))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x162 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x89 (* (/ 1.0 2.0) ?x31)))
 (let ((?x160 (+ 0.0 ?x89)))
 (or (and (< ?x162 ?x160) (< ?x160 (+ ?x161 (/ 1.0 2.0)))) (= ?x160 ?x162))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x190 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x124 (* (/ 1.0 4.0) ?x33)))
 (let ((?x188 (+ 0.0 ?x124)))
 (or (and (< ?x190 ?x188) (< ?x188 (+ ?x189 (/ 1.0 2.0)))) (= ?x188 ?x190))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x177 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x112 (> (- ?x177) ?x198)))
(let (($x98 (or $x112)))
(and $x98))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e0:coord0:+
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e0:coord0:+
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x128 (+ (* 1.0 eps) 0.0)))
 (let (($x97 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x128))))
 (let (($x93 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x128))))
 (and $x93 $x97)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x115 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x109 (+ (/ 72112.0 3125.0) ?x203)))
 (or (and (< ?x115 ?x109) (< ?x109 (+ ?x91 (/ 1.0 2.0)))) (= ?x109 ?x115))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x204 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x108 (+ (/ 78102.0 3125.0) ?x212)))
 (or (and (< ?x204 ?x108) (< ?x108 (+ ?x126 (/ 1.0 2.0)))) (= ?x108 ?x204))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x17 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x19 (+ 0.0 ?x203)))
 (or (and (< ?x17 ?x19) (< ?x19 (+ ?x161 (/ 1.0 2.0)))) (= ?x19 ?x17))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x196 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ 0.0 ?x212)))
 (or (and (< ?x196 ?x234) (< ?x234 (+ ?x189 (/ 1.0 2.0)))) (= ?x234 ?x196))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x223 (* (/ 1.0 2.0) xi0)))
(let ((?x224 (+ 0.0 ?x223)))
(let ((?x259 (+ ?x224 (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x177 (* 1.0 (- ?x155 ?x259))))
(let (($x77 (> ?x177 ?x198)))
(let (($x176 (or $x77)))
(and $x176)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e0:coord0:-
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e0:coord0:-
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x128 (+ (* 1.0 eps) 0.0)))
 (let (($x97 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x128))))
 (let (($x93 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x128))))
 (and $x93 $x97)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x115 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x109 (+ (/ 72112.0 3125.0) ?x203)))
 (or (and (< ?x115 ?x109) (< ?x109 (+ ?x91 (/ 1.0 2.0)))) (= ?x109 ?x115))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x204 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x108 (+ (/ 78102.0 3125.0) ?x212)))
 (or (and (< ?x204 ?x108) (< ?x108 (+ ?x126 (/ 1.0 2.0)))) (= ?x108 ?x204))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x17 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x19 (+ 0.0 ?x203)))
 (or (and (< ?x17 ?x19) (< ?x19 (+ ?x161 (/ 1.0 2.0)))) (= ?x19 ?x17))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x196 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ 0.0 ?x212)))
 (or (and (< ?x196 ?x234) (< ?x234 (+ ?x189 (/ 1.0 2.0)))) (= ?x234 ?x196))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x223 (* (/ 1.0 2.0) xi0)))
(let ((?x224 (+ 0.0 ?x223)))
(let ((?x259 (+ ?x224 (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x177 (* 1.0 (- ?x155 ?x259))))
(let (($x98 (> (- ?x177) ?x198)))
(let (($x142 (or $x98)))
(and $x142)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e0:coord1:+
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e0:coord1:+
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x128 (+ (* 1.0 eps) 0.0)))
 (let (($x97 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x128))))
 (let (($x93 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x128))))
 (and $x93 $x97)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x115 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x109 (+ (/ 72112.0 3125.0) ?x203)))
 (or (and (< ?x115 ?x109) (< ?x109 (+ ?x91 (/ 1.0 2.0)))) (= ?x109 ?x115))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x204 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x108 (+ (/ 78102.0 3125.0) ?x212)))
 (or (and (< ?x204 ?x108) (< ?x108 (+ ?x126 (/ 1.0 2.0)))) (= ?x108 ?x204))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x17 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x19 (+ 0.0 ?x203)))
 (or (and (< ?x17 ?x19) (< ?x19 (+ ?x161 (/ 1.0 2.0)))) (= ?x19 ?x17))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x196 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ 0.0 ?x212)))
 (or (and (< ?x196 ?x234) (< ?x234 (+ ?x189 (/ 1.0 2.0)))) (= ?x234 ?x196))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x227 (* (/ 1.0 4.0) xi1)))
(let ((?x228 (+ 0.0 ?x227)))
(let ((?x261 (+ ?x228 (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x41 (* 1.0 (- ?x156 ?x261))))
(let (($x53 (> ?x41 ?x198)))
(let (($x59 (or $x53)))
(and $x59)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e0:coord1:-
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e0:coord1:-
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x128 (+ (* 1.0 eps) 0.0)))
 (let (($x97 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x128))))
 (let (($x93 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x128))))
 (and $x93 $x97)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x115 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x109 (+ (/ 72112.0 3125.0) ?x203)))
 (or (and (< ?x115 ?x109) (< ?x109 (+ ?x91 (/ 1.0 2.0)))) (= ?x109 ?x115))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x204 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x108 (+ (/ 78102.0 3125.0) ?x212)))
 (or (and (< ?x204 ?x108) (< ?x108 (+ ?x126 (/ 1.0 2.0)))) (= ?x108 ?x204))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x17 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x19 (+ 0.0 ?x203)))
 (or (and (< ?x17 ?x19) (< ?x19 (+ ?x161 (/ 1.0 2.0)))) (= ?x19 ?x17))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x196 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ 0.0 ?x212)))
 (or (and (< ?x196 ?x234) (< ?x234 (+ ?x189 (/ 1.0 2.0)))) (= ?x234 ?x196))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x227 (* (/ 1.0 4.0) xi1)))
(let ((?x228 (+ 0.0 ?x227)))
(let ((?x261 (+ ?x228 (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x41 (* 1.0 (- ?x156 ?x261))))
(let (($x141 (> (- ?x41) ?x198)))
(let (($x78 (or $x141)))
(and $x78)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e1:coord0:+
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e1:coord0:+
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x128 (+ (* 1.0 eps) 0.0)))
 (let (($x97 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x128))))
 (let (($x93 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x128))))
 (and $x93 $x97)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x115 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x109 (+ (/ 72112.0 3125.0) ?x203)))
 (or (and (< ?x115 ?x109) (< ?x109 (+ ?x91 (/ 1.0 2.0)))) (= ?x109 ?x115))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x204 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x108 (+ (/ 78102.0 3125.0) ?x212)))
 (or (and (< ?x204 ?x108) (< ?x108 (+ ?x126 (/ 1.0 2.0)))) (= ?x108 ?x204))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x17 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x19 (+ 0.0 ?x203)))
 (or (and (< ?x17 ?x19) (< ?x19 (+ ?x161 (/ 1.0 2.0)))) (= ?x19 ?x17))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x196 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ 0.0 ?x212)))
 (or (and (< ?x196 ?x234) (< ?x234 (+ ?x189 (/ 1.0 2.0)))) (= ?x234 ?x196))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x223 (* (/ 1.0 2.0) xi0)))
(let ((?x224 (+ 0.0 ?x223)))
(let ((?x259 (+ ?x224 (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x177 (* 1.0 (- ?x155 ?x259))))
(let (($x77 (> ?x177 ?x198)))
(let (($x78 (or $x77)))
(and $x78)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e1:coord0:-
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e1:coord0:-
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x128 (+ (* 1.0 eps) 0.0)))
 (let (($x97 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x128))))
 (let (($x93 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x128))))
 (and $x93 $x97)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x115 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x109 (+ (/ 72112.0 3125.0) ?x203)))
 (or (and (< ?x115 ?x109) (< ?x109 (+ ?x91 (/ 1.0 2.0)))) (= ?x109 ?x115))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x204 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x108 (+ (/ 78102.0 3125.0) ?x212)))
 (or (and (< ?x204 ?x108) (< ?x108 (+ ?x126 (/ 1.0 2.0)))) (= ?x108 ?x204))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x17 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x19 (+ 0.0 ?x203)))
 (or (and (< ?x17 ?x19) (< ?x19 (+ ?x161 (/ 1.0 2.0)))) (= ?x19 ?x17))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x196 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ 0.0 ?x212)))
 (or (and (< ?x196 ?x234) (< ?x234 (+ ?x189 (/ 1.0 2.0)))) (= ?x234 ?x196))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x223 (* (/ 1.0 2.0) xi0)))
(let ((?x224 (+ 0.0 ?x223)))
(let ((?x259 (+ ?x224 (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x177 (* 1.0 (- ?x155 ?x259))))
(let (($x98 (> (- ?x177) ?x198)))
(let (($x168 (or $x98)))
(and $x168)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e1:coord1:+
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e1:coord1:+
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x128 (+ (* 1.0 eps) 0.0)))
 (let (($x97 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x128))))
 (let (($x93 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x128))))
 (and $x93 $x97)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x115 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x109 (+ (/ 72112.0 3125.0) ?x203)))
 (or (and (< ?x115 ?x109) (< ?x109 (+ ?x91 (/ 1.0 2.0)))) (= ?x109 ?x115))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x204 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x108 (+ (/ 78102.0 3125.0) ?x212)))
 (or (and (< ?x204 ?x108) (< ?x108 (+ ?x126 (/ 1.0 2.0)))) (= ?x108 ?x204))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x17 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x19 (+ 0.0 ?x203)))
 (or (and (< ?x17 ?x19) (< ?x19 (+ ?x161 (/ 1.0 2.0)))) (= ?x19 ?x17))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x196 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ 0.0 ?x212)))
 (or (and (< ?x196 ?x234) (< ?x234 (+ ?x189 (/ 1.0 2.0)))) (= ?x234 ?x196))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x227 (* (/ 1.0 4.0) xi1)))
(let ((?x228 (+ 0.0 ?x227)))
(let ((?x261 (+ ?x228 (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x41 (* 1.0 (- ?x156 ?x261))))
(let (($x53 (> ?x41 ?x198)))
(let (($x239 (or $x53)))
(and $x239)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e1:coord1:-
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e1:coord1:-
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x128 (+ (* 1.0 eps) 0.0)))
 (let (($x97 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x128))))
 (let (($x93 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x128))))
 (and $x93 $x97)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x115 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x109 (+ (/ 72112.0 3125.0) ?x203)))
 (or (and (< ?x115 ?x109) (< ?x109 (+ ?x91 (/ 1.0 2.0)))) (= ?x109 ?x115))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x204 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x108 (+ (/ 78102.0 3125.0) ?x212)))
 (or (and (< ?x204 ?x108) (< ?x108 (+ ?x126 (/ 1.0 2.0)))) (= ?x108 ?x204))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x17 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x19 (+ 0.0 ?x203)))
 (or (and (< ?x17 ?x19) (< ?x19 (+ ?x161 (/ 1.0 2.0)))) (= ?x19 ?x17))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x196 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ 0.0 ?x212)))
 (or (and (< ?x196 ?x234) (< ?x234 (+ ?x189 (/ 1.0 2.0)))) (= ?x234 ?x196))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x227 (* (/ 1.0 4.0) xi1)))
(let ((?x228 (+ 0.0 ?x227)))
(let ((?x261 (+ ?x228 (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x41 (* 1.0 (- ?x156 ?x261))))
(let (($x141 (> (- ?x41) ?x198)))
(let (($x241 (or $x141)))
(and $x241)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e2:coord0:+
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e2:coord0:+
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x128 (+ (* 1.0 eps) 0.0)))
 (let (($x97 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x128))))
 (let (($x93 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x128))))
 (and $x93 $x97)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x115 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x109 (+ (/ 72112.0 3125.0) ?x203)))
 (or (and (< ?x115 ?x109) (< ?x109 (+ ?x91 (/ 1.0 2.0)))) (= ?x109 ?x115))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x204 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x108 (+ (/ 78102.0 3125.0) ?x212)))
 (or (and (< ?x204 ?x108) (< ?x108 (+ ?x126 (/ 1.0 2.0)))) (= ?x108 ?x204))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x17 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x19 (+ 0.0 ?x203)))
 (or (and (< ?x17 ?x19) (< ?x19 (+ ?x161 (/ 1.0 2.0)))) (= ?x19 ?x17))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x196 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ 0.0 ?x212)))
 (or (and (< ?x196 ?x234) (< ?x234 (+ ?x189 (/ 1.0 2.0)))) (= ?x234 ?x196))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x239 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x142 (> ?x239 ?x198)))
(let (($x176 (or $x142)))
(and $x176))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e2:coord0:-
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e2:coord0:-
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x128 (+ (* 1.0 eps) 0.0)))
 (let (($x97 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x128))))
 (let (($x93 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x128))))
 (and $x93 $x97)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x115 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x109 (+ (/ 72112.0 3125.0) ?x203)))
 (or (and (< ?x115 ?x109) (< ?x109 (+ ?x91 (/ 1.0 2.0)))) (= ?x109 ?x115))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x204 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x108 (+ (/ 78102.0 3125.0) ?x212)))
 (or (and (< ?x204 ?x108) (< ?x108 (+ ?x126 (/ 1.0 2.0)))) (= ?x108 ?x204))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x17 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x19 (+ 0.0 ?x203)))
 (or (and (< ?x17 ?x19) (< ?x19 (+ ?x161 (/ 1.0 2.0)))) (= ?x19 ?x17))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x196 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ 0.0 ?x212)))
 (or (and (< ?x196 ?x234) (< ?x234 (+ ?x189 (/ 1.0 2.0)))) (= ?x234 ?x196))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x239 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x29 (> (- ?x239) ?x198)))
(let (($x72 (or $x29)))
(and $x72))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e2:coord1:+
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e2:coord1:+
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x128 (+ (* 1.0 eps) 0.0)))
 (let (($x97 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x128))))
 (let (($x93 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x128))))
 (and $x93 $x97)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x115 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x109 (+ (/ 72112.0 3125.0) ?x203)))
 (or (and (< ?x115 ?x109) (< ?x109 (+ ?x91 (/ 1.0 2.0)))) (= ?x109 ?x115))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x204 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x108 (+ (/ 78102.0 3125.0) ?x212)))
 (or (and (< ?x204 ?x108) (< ?x108 (+ ?x126 (/ 1.0 2.0)))) (= ?x108 ?x204))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x17 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x19 (+ 0.0 ?x203)))
 (or (and (< ?x17 ?x19) (< ?x19 (+ ?x161 (/ 1.0 2.0)))) (= ?x19 ?x17))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x196 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ 0.0 ?x212)))
 (or (and (< ?x196 ?x234) (< ?x234 (+ ?x189 (/ 1.0 2.0)))) (= ?x234 ?x196))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x138 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x139 (> ?x138 ?x198)))
(let (($x151 (or $x139)))
(and $x151))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e2:coord1:-
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e2:coord1:-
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x128 (+ (* 1.0 eps) 0.0)))
 (let (($x97 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x128))))
 (let (($x93 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x128))))
 (and $x93 $x97)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x115 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x109 (+ (/ 72112.0 3125.0) ?x203)))
 (or (and (< ?x115 ?x109) (< ?x109 (+ ?x91 (/ 1.0 2.0)))) (= ?x109 ?x115))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x204 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x108 (+ (/ 78102.0 3125.0) ?x212)))
 (or (and (< ?x204 ?x108) (< ?x108 (+ ?x126 (/ 1.0 2.0)))) (= ?x108 ?x204))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x17 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x19 (+ 0.0 ?x203)))
 (or (and (< ?x17 ?x19) (< ?x19 (+ ?x161 (/ 1.0 2.0)))) (= ?x19 ?x17))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x196 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ 0.0 ?x212)))
 (or (and (< ?x196 ?x234) (< ?x234 (+ ?x189 (/ 1.0 2.0)))) (= ?x234 ?x196))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x138 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x82 (> (- ?x138) ?x198)))
(let (($x78 (or $x82)))
(and $x78))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e3:coord0:+
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e3:coord0:+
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x128 (+ (* 1.0 eps) 0.0)))
 (let (($x97 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x128))))
 (let (($x93 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x128))))
 (and $x93 $x97)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x115 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x109 (+ (/ 72112.0 3125.0) ?x203)))
 (or (and (< ?x115 ?x109) (< ?x109 (+ ?x91 (/ 1.0 2.0)))) (= ?x109 ?x115))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x204 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x108 (+ (/ 78102.0 3125.0) ?x212)))
 (or (and (< ?x204 ?x108) (< ?x108 (+ ?x126 (/ 1.0 2.0)))) (= ?x108 ?x204))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x17 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x19 (+ 0.0 ?x203)))
 (or (and (< ?x17 ?x19) (< ?x19 (+ ?x161 (/ 1.0 2.0)))) (= ?x19 ?x17))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x196 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ 0.0 ?x212)))
 (or (and (< ?x196 ?x234) (< ?x234 (+ ?x189 (/ 1.0 2.0)))) (= ?x234 ?x196))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x239 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x142 (> ?x239 ?x198)))
(let (($x78 (or $x142)))
(and $x78))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e3:coord0:-
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e3:coord0:-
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x128 (+ (* 1.0 eps) 0.0)))
 (let (($x97 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x128))))
 (let (($x93 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x128))))
 (and $x93 $x97)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x115 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x109 (+ (/ 72112.0 3125.0) ?x203)))
 (or (and (< ?x115 ?x109) (< ?x109 (+ ?x91 (/ 1.0 2.0)))) (= ?x109 ?x115))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x204 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x108 (+ (/ 78102.0 3125.0) ?x212)))
 (or (and (< ?x204 ?x108) (< ?x108 (+ ?x126 (/ 1.0 2.0)))) (= ?x108 ?x204))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x17 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x19 (+ 0.0 ?x203)))
 (or (and (< ?x17 ?x19) (< ?x19 (+ ?x161 (/ 1.0 2.0)))) (= ?x19 ?x17))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x196 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ 0.0 ?x212)))
 (or (and (< ?x196 ?x234) (< ?x234 (+ ?x189 (/ 1.0 2.0)))) (= ?x234 ?x196))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x239 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x29 (> (- ?x239) ?x198)))
(let (($x246 (or $x29)))
(and $x246))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e3:coord1:+
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e3:coord1:+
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x128 (+ (* 1.0 eps) 0.0)))
 (let (($x97 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x128))))
 (let (($x93 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x128))))
 (and $x93 $x97)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x115 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x109 (+ (/ 72112.0 3125.0) ?x203)))
 (or (and (< ?x115 ?x109) (< ?x109 (+ ?x91 (/ 1.0 2.0)))) (= ?x109 ?x115))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x204 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x108 (+ (/ 78102.0 3125.0) ?x212)))
 (or (and (< ?x204 ?x108) (< ?x108 (+ ?x126 (/ 1.0 2.0)))) (= ?x108 ?x204))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x17 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x19 (+ 0.0 ?x203)))
 (or (and (< ?x17 ?x19) (< ?x19 (+ ?x161 (/ 1.0 2.0)))) (= ?x19 ?x17))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x196 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ 0.0 ?x212)))
 (or (and (< ?x196 ?x234) (< ?x234 (+ ?x189 (/ 1.0 2.0)))) (= ?x234 ?x196))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x138 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x139 (> ?x138 ?x198)))
(let (($x51 (or $x139)))
(and $x51))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:00:u1:e3:coord1:-
; expected status: unsat
; mode 00, abstract input ['8/125'], piece e3:coord1:-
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
(declare-fun s_e2_k0 () Int)
(declare-fun s_e2_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x128 (+ (* 1.0 eps) 0.0)))
 (let (($x97 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x128))))
 (let (($x93 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x128) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x128))))
 (and $x93 $x97)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x115 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x109 (+ (/ 72112.0 3125.0) ?x203)))
 (or (and (< ?x115 ?x109) (< ?x109 (+ ?x91 (/ 1.0 2.0)))) (= ?x109 ?x115))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x204 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x108 (+ (/ 78102.0 3125.0) ?x212)))
 (or (and (< ?x204 ?x108) (< ?x108 (+ ?x126 (/ 1.0 2.0)))) (= ?x108 ?x204))))))))
(assert
 (let ((?x161 (to_real s_e2_k0)))
 (let ((?x17 (- ?x161 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x203 (* (/ 1.0 2.0) ?x31)))
 (let ((?x19 (+ 0.0 ?x203)))
 (or (and (< ?x17 ?x19) (< ?x19 (+ ?x161 (/ 1.0 2.0)))) (= ?x19 ?x17))))))))
(assert
 (let ((?x189 (to_real s_e2_k1)))
 (let ((?x196 (- ?x189 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x212 (* (/ 1.0 4.0) ?x33)))
 (let ((?x234 (+ 0.0 ?x212)))
 (or (and (< ?x196 ?x234) (< ?x234 (+ ?x189 (/ 1.0 2.0)))) (= ?x234 ?x196))))))))
(assert
 (let (($x218 (and (and (>= s_e2_k0 0) (<= s_e2_k0 40)) (and (>= s_e2_k1 0) (<= s_e2_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157 $x218 $x218))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x138 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e2_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x82 (> (- ?x138) ?x198)))
(let (($x176 (or $x82)))
(and $x176))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u0:e0:coord0:+
; expected status: unsat
; mode 01, abstract input ['4/125'], piece e0:coord0:+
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
(declare-fun s_e1_k0 () Int)
(declare-fun s_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x209 (+ (* 1.0 eps) 0.0)))
 (let (($x149 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x209) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x209))))
 (let (($x173 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x209) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x209))))
 (and $x173 $x149)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x106 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x244 (* (/ 1.0 2.0) ?x31)))
 (let ((?x184 (+ (/ 36056.0 3125.0) ?x244)))
 (or (and (< ?x106 ?x184) (< ?x184 (+ ?x91 (/ 1.0 2.0)))) (= ?x184 ?x106))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x245 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x253 (* (/ 1.0 4.0) ?x33)))
 (let ((?x182 (+ (/ 39051.0 3125.0) ?x253)))
 (or (and (< ?x245 ?x182) (< ?x182 (+ ?x126 (/ 1.0 2.0)))) (= ?x182 ?x245))))))))
(assert
 (let ((?x192 (to_real s_e1_k0)))
 (let ((?x191 (- ?x192 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x244 (* (/ 1.0 2.0) ?x31)))
 (let ((?x193 (+ 0.0 ?x244)))
 (or (and (< ?x191 ?x193) (< ?x193 (+ ?x192 (/ 1.0 2.0)))) (= ?x193 ?x191))))))))
(assert
 (let ((?x172 (to_real s_e1_k1)))
 (let ((?x236 (- ?x172 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x253 (* (/ 1.0 4.0) ?x33)))
 (let ((?x59 (+ 0.0 ?x253)))
 (or (and (< ?x236 ?x59) (< ?x59 (+ ?x172 (/ 1.0 2.0)))) (= ?x59 ?x236))))))))
(assert
 (let (($x266 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x266))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x223 (* (/ 1.0 2.0) xi0)))
(let ((?x224 (+ 0.0 ?x223)))
(let ((?x272 (+ ?x224 (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x185 (* 1.0 (- ?x155 ?x272))))
(let (($x186 (> ?x185 ?x198)))
(let (($x216 (or $x186)))
(and $x216)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u0:e0:coord0:-
; expected status: unsat
; mode 01, abstract input ['4/125'], piece e0:coord0:-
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
(declare-fun s_e1_k0 () Int)
(declare-fun s_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x209 (+ (* 1.0 eps) 0.0)))
 (let (($x149 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x209) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x209))))
 (let (($x173 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x209) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x209))))
 (and $x173 $x149)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x106 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x244 (* (/ 1.0 2.0) ?x31)))
 (let ((?x184 (+ (/ 36056.0 3125.0) ?x244)))
 (or (and (< ?x106 ?x184) (< ?x184 (+ ?x91 (/ 1.0 2.0)))) (= ?x184 ?x106))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x245 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x253 (* (/ 1.0 4.0) ?x33)))
 (let ((?x182 (+ (/ 39051.0 3125.0) ?x253)))
 (or (and (< ?x245 ?x182) (< ?x182 (+ ?x126 (/ 1.0 2.0)))) (= ?x182 ?x245))))))))
(assert
 (let ((?x192 (to_real s_e1_k0)))
 (let ((?x191 (- ?x192 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x244 (* (/ 1.0 2.0) ?x31)))
 (let ((?x193 (+ 0.0 ?x244)))
 (or (and (< ?x191 ?x193) (< ?x193 (+ ?x192 (/ 1.0 2.0)))) (= ?x193 ?x191))))))))
(assert
 (let ((?x172 (to_real s_e1_k1)))
 (let ((?x236 (- ?x172 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x253 (* (/ 1.0 4.0) ?x33)))
 (let ((?x59 (+ 0.0 ?x253)))
 (or (and (< ?x236 ?x59) (< ?x59 (+ ?x172 (/ 1.0 2.0)))) (= ?x59 ?x236))))))))
(assert
 (let (($x266 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x266))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x223 (* (/ 1.0 2.0) xi0)))
(let ((?x224 (+ 0.0 ?x223)))
(let ((?x272 (+ ?x224 (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x185 (* 1.0 (- ?x155 ?x272))))
(let (($x159 (> (- ?x185) ?x198)))
(let (($x43 (or $x159)))
(and $x43)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u0:e0:coord1:+
; expected status: unsat
; mode 01, abstract input ['4/125'], piece e0:coord1:+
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
(declare-fun s_e1_k0 () Int)
(declare-fun s_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x209 (+ (* 1.0 eps) 0.0)))
 (let (($x149 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x209) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x209))))
 (let (($x173 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x209) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x209))))
 (and $x173 $x149)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x106 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x244 (* (/ 1.0 2.0) ?x31)))
 (let ((?x184 (+ (/ 36056.0 3125.0) ?x244)))
 (or (and (< ?x106 ?x184) (< ?x184 (+ ?x91 (/ 1.0 2.0)))) (= ?x184 ?x106))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x245 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x253 (* (/ 1.0 4.0) ?x33)))
 (let ((?x182 (+ (/ 39051.0 3125.0) ?x253)))
 (or (and (< ?x245 ?x182) (< ?x182 (+ ?x126 (/ 1.0 2.0)))) (= ?x182 ?x245))))))))
(assert
 (let ((?x192 (to_real s_e1_k0)))
 (let ((?x191 (- ?x192 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x244 (* (/ 1.0 2.0) ?x31)))
 (let ((?x193 (+ 0.0 ?x244)))
 (or (and (< ?x191 ?x193) (< ?x193 (+ ?x192 (/ 1.0 2.0)))) (= ?x193 ?x191))))))))
(assert
 (let ((?x172 (to_real s_e1_k1)))
 (let ((?x236 (- ?x172 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x253 (* (/ 1.0 4.0) ?x33)))
 (let ((?x59 (+ 0.0 ?x253)))
 (or (and (< ?x236 ?x59) (< ?x59 (+ ?x172 (/ 1.0 2.0)))) (= ?x59 ?x236))))))))
(assert
 (let (($x266 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x266))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x227 (* (/ 1.0 4.0) xi1)))
(let ((?x228 (+ 0.0 ?x227)))
(let ((?x274 (+ ?x228 (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x214 (* 1.0 (- ?x156 ?x274))))
(let (($x215 (> ?x214 ?x198)))
(let (($x95 (or $x215)))
(and $x95)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u0:e0:coord1:-
; expected status: unsat
; mode 01, abstract input ['4/125'], piece e0:coord1:-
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
(declare-fun s_e1_k0 () Int)
(declare-fun s_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x209 (+ (* 1.0 eps) 0.0)))
 (let (($x149 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x209) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x209))))
 (let (($x173 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x209) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x209))))
 (and $x173 $x149)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x106 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x244 (* (/ 1.0 2.0) ?x31)))
 (let ((?x184 (+ (/ 36056.0 3125.0) ?x244)))
 (or (and (< ?x106 ?x184) (< ?x184 (+ ?x91 (/ 1.0 2.0)))) (= ?x184 ?x106))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x245 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x253 (* (/ 1.0 4.0) ?x33)))
 (let ((?x182 (+ (/ 39051.0 3125.0) ?x253)))
 (or (and (< ?x245 ?x182) (< ?x182 (+ ?x126 (/ 1.0 2.0)))) (= ?x182 ?x245))))))))
(assert
 (let ((?x192 (to_real s_e1_k0)))
 (let ((?x191 (- ?x192 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x244 (* (/ 1.0 2.0) ?x31)))
 (let ((?x193 (+ 0.0 ?x244)))
 (or (and (< ?x191 ?x193) (< ?x193 (+ ?x192 (/ 1.0 2.0)))) (= ?x193 ?x191))))))))
(assert
 (let ((?x172 (to_real s_e1_k1)))
 (let ((?x236 (- ?x172 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x253 (* (/ 1.0 4.0) ?x33)))
 (let ((?x59 (+ 0.0 ?x253)))
 (or (and (< ?x236 ?x59) (< ?x59 (+ ?x172 (/ 1.0 2.0)))) (= ?x59 ?x236))))))))
(assert
 (let (($x266 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x266))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x227 (* (/ 1.0 4.0) xi1)))
(let ((?x228 (+ 0.0 ?x227)))
(let ((?x274 (+ ?x228 (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x214 (* 1.0 (- ?x156 ?x274))))
(let (($x161 (> (- ?x214) ?x198)))
(let (($x170 (or $x161)))
(and $x170)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u0:e1:coord0:+
; expected status: unsat
; mode 01, abstract input ['4/125'], piece e1:coord0:+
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
(declare-fun s_e1_k0 () Int)
(declare-fun s_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x209 (+ (* 1.0 eps) 0.0)))
 (let (($x149 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x209) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x209))))
 (let (($x173 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x209) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x209))))
 (and $x173 $x149)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x106 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x244 (* (/ 1.0 2.0) ?x31)))
 (let ((?x184 (+ (/ 36056.0 3125.0) ?x244)))
 (or (and (< ?x106 ?x184) (< ?x184 (+ ?x91 (/ 1.0 2.0)))) (= ?x184 ?x106))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x245 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x253 (* (/ 1.0 4.0) ?x33)))
 (let ((?x182 (+ (/ 39051.0 3125.0) ?x253)))
 (or (and (< ?x245 ?x182) (< ?x182 (+ ?x126 (/ 1.0 2.0)))) (= ?x182 ?x245))))))))
(assert
 (let ((?x192 (to_real s_e1_k0)))
 (let ((?x191 (- ?x192 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x244 (* (/ 1.0 2.0) ?x31)))
 (let ((?x193 (+ 0.0 ?x244)))
 (or (and (< ?x191 ?x193) (< ?x193 (+ ?x192 (/ 1.0 2.0)))) (= ?x193 ?x191))))))))
(assert
 (let ((?x172 (to_real s_e1_k1)))
 (let ((?x236 (- ?x172 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x253 (* (/ 1.0 4.0) ?x33)))
 (let ((?x59 (+ 0.0 ?x253)))
 (or (and (< ?x236 ?x59) (< ?x59 (+ ?x172 (/ 1.0 2.0)))) (= ?x59 ?x236))))))))
(assert
 (let (($x266 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x266))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x95 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x270 (> ?x95 ?x198)))
(let (($x96 (or $x270)))
(and $x96))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u0:e1:coord0:-
; expected status: unsat
; mode 01, abstract input ['4/125'], piece e1:coord0:-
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
(declare-fun s_e1_k0 () Int)
(declare-fun s_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x209 (+ (* 1.0 eps) 0.0)))
 (let (($x149 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x209) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x209))))
 (let (($x173 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x209) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x209))))
 (and $x173 $x149)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x106 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x244 (* (/ 1.0 2.0) ?x31)))
 (let ((?x184 (+ (/ 36056.0 3125.0) ?x244)))
 (or (and (< ?x106 ?x184) (< ?x184 (+ ?x91 (/ 1.0 2.0)))) (= ?x184 ?x106))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x245 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x253 (* (/ 1.0 4.0) ?x33)))
 (let ((?x182 (+ (/ 39051.0 3125.0) ?x253)))
 (or (and (< ?x245 ?x182) (< ?x182 (+ ?x126 (/ 1.0 2.0)))) (= ?x182 ?x245))))))))
(assert
 (let ((?x192 (to_real s_e1_k0)))
 (let ((?x191 (- ?x192 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x244 (* (/ 1.0 2.0) ?x31)))
 (let ((?x193 (+ 0.0 ?x244)))
 (or (and (< ?x191 ?x193) (< ?x193 (+ ?x192 (/ 1.0 2.0)))) (= ?x193 ?x191))))))))
(assert
 (let ((?x172 (to_real s_e1_k1)))
 (let ((?x236 (- ?x172 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x253 (* (/ 1.0 4.0) ?x33)))
 (let ((?x59 (+ 0.0 ?x253)))
 (or (and (< ?x236 ?x59) (< ?x59 (+ ?x172 (/ 1.0 2.0)))) (= ?x59 ?x236))))))))
(assert
 (let (($x266 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x266))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x95 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x93 (> (- ?x95) ?x198)))
(let (($x189 (or $x93)))
(and $x189))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u0:e1:coord1:+
; expected status: unsat
; mode 01, abstract input ['4/125'], piece e1:coord1:+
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
(declare-fun s_e1_k0 () Int)
(declare-fun s_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x209 (+ (* 1.0 eps) 0.0)))
 (let (($x149 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x209) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x209))))
 (let (($x173 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x209) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x209))))
 (and $x173 $x149)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x106 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x244 (* (/ 1.0 2.0) ?x31)))
 (let ((?x184 (+ (/ 36056.0 3125.0) ?x244)))
 (or (and (< ?x106 ?x184) (< ?x184 (+ ?x91 (/ 1.0 2.0)))) (= ?x184 ?x106))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x245 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x253 (* (/ 1.0 4.0) ?x33)))
 (let ((?x182 (+ (/ 39051.0 3125.0) ?x253)))
 (or (and (< ?x245 ?x182) (< ?x182 (+ ?x126 (/ 1.0 2.0)))) (= ?x182 ?x245))))))))
(assert
 (let ((?x192 (to_real s_e1_k0)))
 (let ((?x191 (- ?x192 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x244 (* (/ 1.0 2.0) ?x31)))
 (let ((?x193 (+ 0.0 ?x244)))
 (or (and (< ?x191 ?x193) (< ?x193 (+ ?x192 (/ 1.0 2.0)))) (= ?x193 ?x191))))))))
(assert
 (let ((?x172 (to_real s_e1_k1)))
 (let ((?x236 (- ?x172 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x253 (* (/ 1.0 4.0) ?x33)))
 (let ((?x59 (+ 0.0 ?x253)))
 (or (and (< ?x236 ?x59) (< ?x59 (+ ?x172 (/ 1.0 2.0)))) (= ?x59 ?x236))))))))
(assert
 (let (($x266 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x266))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x240 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x56 (> ?x240 ?x198)))
(let (($x63 (or $x56)))
(and $x63))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u0:e1:coord1:-
; expected status: unsat
; mode 01, abstract input ['4/125'], piece e1:coord1:-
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
(declare-fun s_e1_k0 () Int)
(declare-fun s_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x209 (+ (* 1.0 eps) 0.0)))
 (let (($x149 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x209) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x209))))
 (let (($x173 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x209) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x209))))
 (and $x173 $x149)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x106 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x244 (* (/ 1.0 2.0) ?x31)))
 (let ((?x184 (+ (/ 36056.0 3125.0) ?x244)))
 (or (and (< ?x106 ?x184) (< ?x184 (+ ?x91 (/ 1.0 2.0)))) (= ?x184 ?x106))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x245 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x253 (* (/ 1.0 4.0) ?x33)))
 (let ((?x182 (+ (/ 39051.0 3125.0) ?x253)))
 (or (and (< ?x245 ?x182) (< ?x182 (+ ?x126 (/ 1.0 2.0)))) (= ?x182 ?x245))))))))
(assert
 (let ((?x192 (to_real s_e1_k0)))
 (let ((?x191 (- ?x192 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x244 (* (/ 1.0 2.0) ?x31)))
 (let ((?x193 (+ 0.0 ?x244)))
 (or (and (< ?x191 ?x193) (< ?x193 (+ ?x192 (/ 1.0 2.0)))) (= ?x193 ?x191))))))))
(assert
 (let ((?x172 (to_real s_e1_k1)))
 (let ((?x236 (- ?x172 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x253 (* (/ 1.0 4.0) ?x33)))
 (let ((?x59 (+ 0.0 ?x253)))
 (or (and (< ?x236 ?x59) (< ?x59 (+ ?x172 (/ 1.0 2.0)))) (= ?x59 ?x236))))))))
(assert
 (let (($x266 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x266))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x240 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x43 (> (- ?x240) ?x198)))
(let (($x124 (or $x43)))
(and $x124))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u1:e0:coord0:+
; expected status: unsat
; mode 01, abstract input ['8/125'], piece e0:coord0:+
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
(declare-fun s_e1_k0 () Int)
(declare-fun s_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x250 (+ (* 1.0 eps) 0.0)))
 (let (($x23 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x250) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x250))))
 (let (($x145 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x250) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x250))))
 (and $x145 $x23)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x146 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x200 (* (/ 1.0 2.0) ?x31)))
 (let ((?x65 (+ (/ 72112.0 3125.0) ?x200)))
 (or (and (< ?x146 ?x65) (< ?x65 (+ ?x91 (/ 1.0 2.0)))) (= ?x65 ?x146))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x74 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x104 (* (/ 1.0 4.0) ?x33)))
 (let ((?x69 (+ (/ 78102.0 3125.0) ?x104)))
 (or (and (< ?x74 ?x69) (< ?x69 (+ ?x126 (/ 1.0 2.0)))) (= ?x69 ?x74))))))))
(assert
 (let ((?x192 (to_real s_e1_k0)))
 (let ((?x235 (- ?x192 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x200 (* (/ 1.0 2.0) ?x31)))
 (let ((?x179 (+ 0.0 ?x200)))
 (or (and (< ?x235 ?x179) (< ?x179 (+ ?x192 (/ 1.0 2.0)))) (= ?x179 ?x235))))))))
(assert
 (let ((?x172 (to_real s_e1_k1)))
 (let ((?x134 (- ?x172 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x104 (* (/ 1.0 4.0) ?x33)))
 (let ((?x132 (+ 0.0 ?x104)))
 (or (and (< ?x134 ?x132) (< ?x132 (+ ?x172 (/ 1.0 2.0)))) (= ?x132 ?x134))))))))
(assert
 (let (($x266 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x266))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x223 (* (/ 1.0 2.0) xi0)))
(let ((?x224 (+ 0.0 ?x223)))
(let ((?x29 (+ ?x224 (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x240 (* 1.0 (- ?x155 ?x29))))
(let (($x205 (> ?x240 ?x198)))
(let (($x54 (or $x205)))
(and $x54)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u1:e0:coord0:-
; expected status: unsat
; mode 01, abstract input ['8/125'], piece e0:coord0:-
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
(declare-fun s_e1_k0 () Int)
(declare-fun s_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x250 (+ (* 1.0 eps) 0.0)))
 (let (($x23 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x250) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x250))))
 (let (($x145 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x250) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x250))))
 (and $x145 $x23)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x146 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x200 (* (/ 1.0 2.0) ?x31)))
 (let ((?x65 (+ (/ 72112.0 3125.0) ?x200)))
 (or (and (< ?x146 ?x65) (< ?x65 (+ ?x91 (/ 1.0 2.0)))) (= ?x65 ?x146))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x74 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x104 (* (/ 1.0 4.0) ?x33)))
 (let ((?x69 (+ (/ 78102.0 3125.0) ?x104)))
 (or (and (< ?x74 ?x69) (< ?x69 (+ ?x126 (/ 1.0 2.0)))) (= ?x69 ?x74))))))))
(assert
 (let ((?x192 (to_real s_e1_k0)))
 (let ((?x235 (- ?x192 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x200 (* (/ 1.0 2.0) ?x31)))
 (let ((?x179 (+ 0.0 ?x200)))
 (or (and (< ?x235 ?x179) (< ?x179 (+ ?x192 (/ 1.0 2.0)))) (= ?x179 ?x235))))))))
(assert
 (let ((?x172 (to_real s_e1_k1)))
 (let ((?x134 (- ?x172 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x104 (* (/ 1.0 4.0) ?x33)))
 (let ((?x132 (+ 0.0 ?x104)))
 (or (and (< ?x134 ?x132) (< ?x132 (+ ?x172 (/ 1.0 2.0)))) (= ?x132 ?x134))))))))
(assert
 (let (($x266 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x266))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x223 (* (/ 1.0 2.0) xi0)))
(let ((?x224 (+ 0.0 ?x223)))
(let ((?x29 (+ ?x224 (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x240 (* 1.0 (- ?x155 ?x29))))
(let (($x124 (> (- ?x240) ?x198)))
(let (($x64 (or $x124)))
(and $x64)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u1:e0:coord1:+
; expected status: unsat
; mode 01, abstract input ['8/125'], piece e0:coord1:+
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
(declare-fun s_e1_k0 () Int)
(declare-fun s_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x250 (+ (* 1.0 eps) 0.0)))
 (let (($x23 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x250) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x250))))
 (let (($x145 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x250) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x250))))
 (and $x145 $x23)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x146 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x200 (* (/ 1.0 2.0) ?x31)))
 (let ((?x65 (+ (/ 72112.0 3125.0) ?x200)))
 (or (and (< ?x146 ?x65) (< ?x65 (+ ?x91 (/ 1.0 2.0)))) (= ?x65 ?x146))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x74 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x104 (* (/ 1.0 4.0) ?x33)))
 (let ((?x69 (+ (/ 78102.0 3125.0) ?x104)))
 (or (and (< ?x74 ?x69) (< ?x69 (+ ?x126 (/ 1.0 2.0)))) (= ?x69 ?x74))))))))
(assert
 (let ((?x192 (to_real s_e1_k0)))
 (let ((?x235 (- ?x192 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x200 (* (/ 1.0 2.0) ?x31)))
 (let ((?x179 (+ 0.0 ?x200)))
 (or (and (< ?x235 ?x179) (< ?x179 (+ ?x192 (/ 1.0 2.0)))) (= ?x179 ?x235))))))))
(assert
 (let ((?x172 (to_real s_e1_k1)))
 (let ((?x134 (- ?x172 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x104 (* (/ 1.0 4.0) ?x33)))
 (let ((?x132 (+ 0.0 ?x104)))
 (or (and (< ?x134 ?x132) (< ?x132 (+ ?x172 (/ 1.0 2.0)))) (= ?x132 ?x134))))))))
(assert
 (let (($x266 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x266))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x227 (* (/ 1.0 4.0) xi1)))
(let ((?x228 (+ 0.0 ?x227)))
(let ((?x258 (+ ?x228 (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x211 (* 1.0 (- ?x156 ?x258))))
(let (($x89 (> ?x211 ?x198)))
(let (($x125 (or $x89)))
(and $x125)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u1:e0:coord1:-
; expected status: unsat
; mode 01, abstract input ['8/125'], piece e0:coord1:-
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
(declare-fun s_e1_k0 () Int)
(declare-fun s_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x250 (+ (* 1.0 eps) 0.0)))
 (let (($x23 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x250) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x250))))
 (let (($x145 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x250) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x250))))
 (and $x145 $x23)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x146 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x200 (* (/ 1.0 2.0) ?x31)))
 (let ((?x65 (+ (/ 72112.0 3125.0) ?x200)))
 (or (and (< ?x146 ?x65) (< ?x65 (+ ?x91 (/ 1.0 2.0)))) (= ?x65 ?x146))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x74 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x104 (* (/ 1.0 4.0) ?x33)))
 (let ((?x69 (+ (/ 78102.0 3125.0) ?x104)))
 (or (and (< ?x74 ?x69) (< ?x69 (+ ?x126 (/ 1.0 2.0)))) (= ?x69 ?x74))))))))
(assert
 (let ((?x192 (to_real s_e1_k0)))
 (let ((?x235 (- ?x192 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x200 (* (/ 1.0 2.0) ?x31)))
 (let ((?x179 (+ 0.0 ?x200)))
 (or (and (< ?x235 ?x179) (< ?x179 (+ ?x192 (/ 1.0 2.0)))) (= ?x179 ?x235))))))))
(assert
 (let ((?x172 (to_real s_e1_k1)))
 (let ((?x134 (- ?x172 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x104 (* (/ 1.0 4.0) ?x33)))
 (let ((?x132 (+ 0.0 ?x104)))
 (or (and (< ?x134 ?x132) (< ?x132 (+ ?x172 (/ 1.0 2.0)))) (= ?x132 ?x134))))))))
(assert
 (let (($x266 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x266))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x227 (* (/ 1.0 4.0) xi1)))
(let ((?x228 (+ 0.0 ?x227)))
(let ((?x258 (+ ?x228 (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x211 (* 1.0 (- ?x156 ?x258))))
(let (($x190 (> (- ?x211) ?x198)))
(let (($x239 (or $x190)))
(and $x239)))))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u1:e1:coord0:+
; expected status: unsat
; mode 01, abstract input ['8/125'], piece e1:coord0:+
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
(declare-fun s_e1_k0 () Int)
(declare-fun s_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x250 (+ (* 1.0 eps) 0.0)))
 (let (($x23 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x250) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x250))))
 (let (($x145 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x250) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x250))))
 (and $x145 $x23)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x146 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x200 (* (/ 1.0 2.0) ?x31)))
 (let ((?x65 (+ (/ 72112.0 3125.0) ?x200)))
 (or (and (< ?x146 ?x65) (< ?x65 (+ ?x91 (/ 1.0 2.0)))) (= ?x65 ?x146))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x74 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x104 (* (/ 1.0 4.0) ?x33)))
 (let ((?x69 (+ (/ 78102.0 3125.0) ?x104)))
 (or (and (< ?x74 ?x69) (< ?x69 (+ ?x126 (/ 1.0 2.0)))) (= ?x69 ?x74))))))))
(assert
 (let ((?x192 (to_real s_e1_k0)))
 (let ((?x235 (- ?x192 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x200 (* (/ 1.0 2.0) ?x31)))
 (let ((?x179 (+ 0.0 ?x200)))
 (or (and (< ?x235 ?x179) (< ?x179 (+ ?x192 (/ 1.0 2.0)))) (= ?x179 ?x235))))))))
(assert
 (let ((?x172 (to_real s_e1_k1)))
 (let ((?x134 (- ?x172 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x104 (* (/ 1.0 4.0) ?x33)))
 (let ((?x132 (+ 0.0 ?x104)))
 (or (and (< ?x134 ?x132) (< ?x132 (+ ?x172 (/ 1.0 2.0)))) (= ?x132 ?x134))))))))
(assert
 (let (($x266 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x266))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x125 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x48 (> ?x125 ?x198)))
(let (($x178 (or $x48)))
(and $x178))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u1:e1:coord0:-
; expected status: unsat
; mode 01, abstract input ['8/125'], piece e1:coord0:-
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
(declare-fun s_e1_k0 () Int)
(declare-fun s_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x250 (+ (* 1.0 eps) 0.0)))
 (let (($x23 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x250) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x250))))
 (let (($x145 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x250) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x250))))
 (and $x145 $x23)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x146 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x200 (* (/ 1.0 2.0) ?x31)))
 (let ((?x65 (+ (/ 72112.0 3125.0) ?x200)))
 (or (and (< ?x146 ?x65) (< ?x65 (+ ?x91 (/ 1.0 2.0)))) (= ?x65 ?x146))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x74 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x104 (* (/ 1.0 4.0) ?x33)))
 (let ((?x69 (+ (/ 78102.0 3125.0) ?x104)))
 (or (and (< ?x74 ?x69) (< ?x69 (+ ?x126 (/ 1.0 2.0)))) (= ?x69 ?x74))))))))
(assert
 (let ((?x192 (to_real s_e1_k0)))
 (let ((?x235 (- ?x192 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x200 (* (/ 1.0 2.0) ?x31)))
 (let ((?x179 (+ 0.0 ?x200)))
 (or (and (< ?x235 ?x179) (< ?x179 (+ ?x192 (/ 1.0 2.0)))) (= ?x179 ?x235))))))))
(assert
 (let ((?x172 (to_real s_e1_k1)))
 (let ((?x134 (- ?x172 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x104 (* (/ 1.0 4.0) ?x33)))
 (let ((?x132 (+ 0.0 ?x104)))
 (or (and (< ?x134 ?x132) (< ?x132 (+ ?x172 (/ 1.0 2.0)))) (= ?x132 ?x134))))))))
(assert
 (let (($x266 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x266))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x125 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k0)) (+ 0.0 (* (/ 1.0 2.0) xi0))))))
(let (($x131 (> (- ?x125) ?x198)))
(let (($x183 (or $x131)))
(and $x183))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u1:e1:coord1:+
; expected status: unsat
; mode 01, abstract input ['8/125'], piece e1:coord1:+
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
(declare-fun s_e1_k0 () Int)
(declare-fun s_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x250 (+ (* 1.0 eps) 0.0)))
 (let (($x23 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x250) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x250))))
 (let (($x145 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x250) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x250))))
 (and $x145 $x23)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x146 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x200 (* (/ 1.0 2.0) ?x31)))
 (let ((?x65 (+ (/ 72112.0 3125.0) ?x200)))
 (or (and (< ?x146 ?x65) (< ?x65 (+ ?x91 (/ 1.0 2.0)))) (= ?x65 ?x146))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x74 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x104 (* (/ 1.0 4.0) ?x33)))
 (let ((?x69 (+ (/ 78102.0 3125.0) ?x104)))
 (or (and (< ?x74 ?x69) (< ?x69 (+ ?x126 (/ 1.0 2.0)))) (= ?x69 ?x74))))))))
(assert
 (let ((?x192 (to_real s_e1_k0)))
 (let ((?x235 (- ?x192 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x200 (* (/ 1.0 2.0) ?x31)))
 (let ((?x179 (+ 0.0 ?x200)))
 (or (and (< ?x235 ?x179) (< ?x179 (+ ?x192 (/ 1.0 2.0)))) (= ?x179 ?x235))))))))
(assert
 (let ((?x172 (to_real s_e1_k1)))
 (let ((?x134 (- ?x172 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x104 (* (/ 1.0 4.0) ?x33)))
 (let ((?x132 (+ 0.0 ?x104)))
 (or (and (< ?x134 ?x132) (< ?x132 (+ ?x172 (/ 1.0 2.0)))) (= ?x132 ?x134))))))))
(assert
 (let (($x266 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x266))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x51 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x66 (> ?x51 ?x198)))
(let (($x199 (or $x66)))
(and $x199))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:01:u1:e1:coord1:-
; expected status: unsat
; mode 01, abstract input ['8/125'], piece e1:coord1:-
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
(declare-fun s_e1_k0 () Int)
(declare-fun s_e1_k1 () Int)
(assert
 (>= c_k0 0))
(assert
 (<= c_k0 40))
(assert
 (>= c_k1 0))
(assert
 (<= c_k1 40))
(assert
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x250 (+ (* 1.0 eps) 0.0)))
 (let (($x23 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x250) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x250))))
 (let (($x145 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x250) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x250))))
 (and $x145 $x23)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x146 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x200 (* (/ 1.0 2.0) ?x31)))
 (let ((?x65 (+ (/ 72112.0 3125.0) ?x200)))
 (or (and (< ?x146 ?x65) (< ?x65 (+ ?x91 (/ 1.0 2.0)))) (= ?x65 ?x146))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x74 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x104 (* (/ 1.0 4.0) ?x33)))
 (let ((?x69 (+ (/ 78102.0 3125.0) ?x104)))
 (or (and (< ?x74 ?x69) (< ?x69 (+ ?x126 (/ 1.0 2.0)))) (= ?x69 ?x74))))))))
(assert
 (let ((?x192 (to_real s_e1_k0)))
 (let ((?x235 (- ?x192 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x200 (* (/ 1.0 2.0) ?x31)))
 (let ((?x179 (+ 0.0 ?x200)))
 (or (and (< ?x235 ?x179) (< ?x179 (+ ?x192 (/ 1.0 2.0)))) (= ?x179 ?x235))))))))
(assert
 (let ((?x172 (to_real s_e1_k1)))
 (let ((?x134 (- ?x172 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x104 (* (/ 1.0 4.0) ?x33)))
 (let ((?x132 (+ 0.0 ?x104)))
 (or (and (< ?x134 ?x132) (< ?x132 (+ ?x172 (/ 1.0 2.0)))) (= ?x132 ?x134))))))))
(assert
 (let (($x266 (and (and (>= s_e1_k0 0) (<= s_e1_k0 40)) (and (>= s_e1_k1 0) (<= s_e1_k1 40)))))
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x266))))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x51 (* 1.0 (- (* (/ 1.0 100.0) (to_real s_e1_k1)) (+ 0.0 (* (/ 1.0 4.0) xi1))))))
(let (($x94 (> (- ?x51) ?x198)))
(let (($x241 (or $x94)))
(and $x241))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u0:e0:coord0:+
; expected status: unsat
; mode 10, abstract input ['4/125'], piece e0:coord0:+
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x207 (+ (* 1.0 eps) 0.0)))
 (let (($x163 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x207) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x207))))
 (let (($x247 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x207) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x207))))
 (and $x247 $x163)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x26 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x269 (* (/ 1.0 2.0) ?x31)))
 (let ((?x52 (+ (/ 36056.0 3125.0) ?x269)))
 (or (and (< ?x26 ?x52) (< ?x52 (+ ?x91 (/ 1.0 2.0)))) (= ?x52 ?x26))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x11 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x111 (* (/ 1.0 4.0) ?x33)))
 (let ((?x246 (+ (/ 39051.0 3125.0) ?x111)))
 (or (and (< ?x11 ?x246) (< ?x246 (+ ?x126 (/ 1.0 2.0)))) (= ?x246 ?x11))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x27 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x140 (* 1.0 (- ?x155 ?x27))))
(let (($x80 (> ?x140 ?x198)))
(let (($x264 (or $x80)))
(and $x264)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u0:e0:coord0:-
; expected status: unsat
; mode 10, abstract input ['4/125'], piece e0:coord0:-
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x207 (+ (* 1.0 eps) 0.0)))
 (let (($x163 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x207) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x207))))
 (let (($x247 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x207) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x207))))
 (and $x247 $x163)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x26 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x269 (* (/ 1.0 2.0) ?x31)))
 (let ((?x52 (+ (/ 36056.0 3125.0) ?x269)))
 (or (and (< ?x26 ?x52) (< ?x52 (+ ?x91 (/ 1.0 2.0)))) (= ?x52 ?x26))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x11 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x111 (* (/ 1.0 4.0) ?x33)))
 (let ((?x246 (+ (/ 39051.0 3125.0) ?x111)))
 (or (and (< ?x11 ?x246) (< ?x246 (+ ?x126 (/ 1.0 2.0)))) (= ?x246 ?x11))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x27 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x140 (* 1.0 (- ?x155 ?x27))))
(let (($x194 (> (- ?x140) ?x198)))
(let (($x165 (or $x194)))
(and $x165)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u0:e0:coord1:+
; expected status: unsat
; mode 10, abstract input ['4/125'], piece e0:coord1:+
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x207 (+ (* 1.0 eps) 0.0)))
 (let (($x163 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x207) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x207))))
 (let (($x247 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x207) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x207))))
 (and $x247 $x163)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x26 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x269 (* (/ 1.0 2.0) ?x31)))
 (let ((?x52 (+ (/ 36056.0 3125.0) ?x269)))
 (or (and (< ?x26 ?x52) (< ?x52 (+ ?x91 (/ 1.0 2.0)))) (= ?x52 ?x26))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x11 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x111 (* (/ 1.0 4.0) ?x33)))
 (let ((?x246 (+ (/ 39051.0 3125.0) ?x111)))
 (or (and (< ?x11 ?x246) (< ?x246 (+ ?x126 (/ 1.0 2.0)))) (= ?x246 ?x11))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x59 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x262 (* 1.0 (- ?x156 ?x59))))
(let (($x263 (> ?x262 ?x198)))
(let (($x145 (or $x263)))
(and $x145)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u0:e0:coord1:-
; expected status: unsat
; mode 10, abstract input ['4/125'], piece e0:coord1:-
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x207 (+ (* 1.0 eps) 0.0)))
 (let (($x163 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x207) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x207))))
 (let (($x247 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x207) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x207))))
 (and $x247 $x163)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x26 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x269 (* (/ 1.0 2.0) ?x31)))
 (let ((?x52 (+ (/ 36056.0 3125.0) ?x269)))
 (or (and (< ?x26 ?x52) (< ?x52 (+ ?x91 (/ 1.0 2.0)))) (= ?x52 ?x26))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x11 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x111 (* (/ 1.0 4.0) ?x33)))
 (let ((?x246 (+ (/ 39051.0 3125.0) ?x111)))
 (or (and (< ?x11 ?x246) (< ?x246 (+ ?x126 (/ 1.0 2.0)))) (= ?x246 ?x11))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x59 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x262 (* 1.0 (- ?x156 ?x59))))
(let (($x192 (> (- ?x262) ?x198)))
(let (($x83 (or $x192)))
(and $x83)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u0:e1:coord0:+
; expected status: unsat
; mode 10, abstract input ['4/125'], piece e1:coord0:+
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x207 (+ (* 1.0 eps) 0.0)))
 (let (($x163 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x207) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x207))))
 (let (($x247 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x207) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x207))))
 (and $x247 $x163)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x26 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x269 (* (/ 1.0 2.0) ?x31)))
 (let ((?x52 (+ (/ 36056.0 3125.0) ?x269)))
 (or (and (< ?x26 ?x52) (< ?x52 (+ ?x91 (/ 1.0 2.0)))) (= ?x52 ?x26))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x11 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x111 (* (/ 1.0 4.0) ?x33)))
 (let ((?x246 (+ (/ 39051.0 3125.0) ?x111)))
 (or (and (< ?x11 ?x246) (< ?x246 (+ ?x126 (/ 1.0 2.0)))) (= ?x246 ?x11))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x27 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x140 (* 1.0 (- ?x155 ?x27))))
(let (($x80 (> ?x140 ?x198)))
(let (($x83 (or $x80)))
(and $x83)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u0:e1:coord0:-
; expected status: unsat
; mode 10, abstract input ['4/125'], piece e1:coord0:-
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x207 (+ (* 1.0 eps) 0.0)))
 (let (($x163 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x207) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x207))))
 (let (($x247 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x207) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x207))))
 (and $x247 $x163)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x26 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x269 (* (/ 1.0 2.0) ?x31)))
 (let ((?x52 (+ (/ 36056.0 3125.0) ?x269)))
 (or (and (< ?x26 ?x52) (< ?x52 (+ ?x91 (/ 1.0 2.0)))) (= ?x52 ?x26))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x11 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x111 (* (/ 1.0 4.0) ?x33)))
 (let ((?x246 (+ (/ 39051.0 3125.0) ?x111)))
 (or (and (< ?x11 ?x246) (< ?x246 (+ ?x126 (/ 1.0 2.0)))) (= ?x246 ?x11))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x27 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x140 (* 1.0 (- ?x155 ?x27))))
(let (($x194 (> (- ?x140) ?x198)))
(let (($x162 (or $x194)))
(and $x162)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u0:e1:coord1:+
; expected status: unsat
; mode 10, abstract input ['4/125'], piece e1:coord1:+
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x207 (+ (* 1.0 eps) 0.0)))
 (let (($x163 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x207) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x207))))
 (let (($x247 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x207) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x207))))
 (and $x247 $x163)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x26 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x269 (* (/ 1.0 2.0) ?x31)))
 (let ((?x52 (+ (/ 36056.0 3125.0) ?x269)))
 (or (and (< ?x26 ?x52) (< ?x52 (+ ?x91 (/ 1.0 2.0)))) (= ?x52 ?x26))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x11 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x111 (* (/ 1.0 4.0) ?x33)))
 (let ((?x246 (+ (/ 39051.0 3125.0) ?x111)))
 (or (and (< ?x11 ?x246) (< ?x246 (+ ?x126 (/ 1.0 2.0)))) (= ?x246 ?x11))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x59 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x262 (* 1.0 (- ?x156 ?x59))))
(let (($x263 (> ?x262 ?x198)))
(let (($x110 (or $x263)))
(and $x110)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u0:e1:coord1:-
; expected status: unsat
; mode 10, abstract input ['4/125'], piece e1:coord1:-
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x207 (+ (* 1.0 eps) 0.0)))
 (let (($x163 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x207) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x207))))
 (let (($x247 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x207) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x207))))
 (and $x247 $x163)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x26 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x269 (* (/ 1.0 2.0) ?x31)))
 (let ((?x52 (+ (/ 36056.0 3125.0) ?x269)))
 (or (and (< ?x26 ?x52) (< ?x52 (+ ?x91 (/ 1.0 2.0)))) (= ?x52 ?x26))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x11 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x111 (* (/ 1.0 4.0) ?x33)))
 (let ((?x246 (+ (/ 39051.0 3125.0) ?x111)))
 (or (and (< ?x11 ?x246) (< ?x246 (+ ?x126 (/ 1.0 2.0)))) (= ?x246 ?x11))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x59 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x262 (* 1.0 (- ?x156 ?x59))))
(let (($x192 (> (- ?x262) ?x198)))
(let (($x253 (or $x192)))
(and $x253)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u1:e0:coord0:+
; expected status: unsat
; mode 10, abstract input ['8/125'], piece e0:coord0:+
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x249 (+ (* 1.0 eps) 0.0)))
 (let (($x71 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x249) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x249))))
 (let (($x81 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x249) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x249))))
 (and $x81 $x71)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x250 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x105 (* (/ 1.0 2.0) ?x31)))
 (let ((?x78 (+ (/ 72112.0 3125.0) ?x105)))
 (or (and (< ?x250 ?x78) (< ?x78 (+ ?x91 (/ 1.0 2.0)))) (= ?x78 ?x250))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x136 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x60 (* (/ 1.0 4.0) ?x33)))
 (let ((?x203 (+ (/ 78102.0 3125.0) ?x60)))
 (or (and (< ?x136 ?x203) (< ?x203 (+ ?x126 (/ 1.0 2.0)))) (= ?x203 ?x136))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x268 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x27 (* 1.0 (- ?x155 ?x268))))
(let (($x18 (> ?x27 ?x198)))
(let (($x179 (or $x18)))
(and $x179)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u1:e0:coord0:-
; expected status: unsat
; mode 10, abstract input ['8/125'], piece e0:coord0:-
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x249 (+ (* 1.0 eps) 0.0)))
 (let (($x71 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x249) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x249))))
 (let (($x81 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x249) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x249))))
 (and $x81 $x71)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x250 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x105 (* (/ 1.0 2.0) ?x31)))
 (let ((?x78 (+ (/ 72112.0 3125.0) ?x105)))
 (or (and (< ?x250 ?x78) (< ?x78 (+ ?x91 (/ 1.0 2.0)))) (= ?x78 ?x250))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x136 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x60 (* (/ 1.0 4.0) ?x33)))
 (let ((?x203 (+ (/ 78102.0 3125.0) ?x60)))
 (or (and (< ?x136 ?x203) (< ?x203 (+ ?x126 (/ 1.0 2.0)))) (= ?x203 ?x136))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x268 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x27 (* 1.0 (- ?x155 ?x268))))
(let (($x135 (> (- ?x27) ?x198)))
(let (($x83 (or $x135)))
(and $x83)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u1:e0:coord1:+
; expected status: unsat
; mode 10, abstract input ['8/125'], piece e0:coord1:+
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x249 (+ (* 1.0 eps) 0.0)))
 (let (($x71 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x249) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x249))))
 (let (($x81 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x249) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x249))))
 (and $x81 $x71)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x250 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x105 (* (/ 1.0 2.0) ?x31)))
 (let ((?x78 (+ (/ 72112.0 3125.0) ?x105)))
 (or (and (< ?x250 ?x78) (< ?x78 (+ ?x91 (/ 1.0 2.0)))) (= ?x78 ?x250))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x136 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x60 (* (/ 1.0 4.0) ?x33)))
 (let ((?x203 (+ (/ 78102.0 3125.0) ?x60)))
 (or (and (< ?x136 ?x203) (< ?x203 (+ ?x126 (/ 1.0 2.0)))) (= ?x203 ?x136))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x243 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x266 (* 1.0 (- ?x156 ?x243))))
(let (($x192 (> ?x266 ?x198)))
(let (($x19 (or $x192)))
(and $x19)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u1:e0:coord1:-
; expected status: unsat
; mode 10, abstract input ['8/125'], piece e0:coord1:-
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x249 (+ (* 1.0 eps) 0.0)))
 (let (($x71 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x249) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x249))))
 (let (($x81 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x249) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x249))))
 (and $x81 $x71)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x250 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x105 (* (/ 1.0 2.0) ?x31)))
 (let ((?x78 (+ (/ 72112.0 3125.0) ?x105)))
 (or (and (< ?x250 ?x78) (< ?x78 (+ ?x91 (/ 1.0 2.0)))) (= ?x78 ?x250))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x136 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x60 (* (/ 1.0 4.0) ?x33)))
 (let ((?x203 (+ (/ 78102.0 3125.0) ?x60)))
 (or (and (< ?x136 ?x203) (< ?x203 (+ ?x126 (/ 1.0 2.0)))) (= ?x203 ?x136))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x243 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x266 (* 1.0 (- ?x156 ?x243))))
(let (($x63 (> (- ?x266) ?x198)))
(let (($x94 (or $x63)))
(and $x94)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u1:e1:coord0:+
; expected status: unsat
; mode 10, abstract input ['8/125'], piece e1:coord0:+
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x249 (+ (* 1.0 eps) 0.0)))
 (let (($x71 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x249) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x249))))
 (let (($x81 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x249) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x249))))
 (and $x81 $x71)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x250 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x105 (* (/ 1.0 2.0) ?x31)))
 (let ((?x78 (+ (/ 72112.0 3125.0) ?x105)))
 (or (and (< ?x250 ?x78) (< ?x78 (+ ?x91 (/ 1.0 2.0)))) (= ?x78 ?x250))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x136 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x60 (* (/ 1.0 4.0) ?x33)))
 (let ((?x203 (+ (/ 78102.0 3125.0) ?x60)))
 (or (and (< ?x136 ?x203) (< ?x203 (+ ?x126 (/ 1.0 2.0)))) (= ?x203 ?x136))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x268 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x27 (* 1.0 (- ?x155 ?x268))))
(let (($x18 (> ?x27 ?x198)))
(let (($x94 (or $x18)))
(and $x94)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u1:e1:coord0:-
; expected status: unsat
; mode 10, abstract input ['8/125'], piece e1:coord0:-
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x249 (+ (* 1.0 eps) 0.0)))
 (let (($x71 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x249) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x249))))
 (let (($x81 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x249) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x249))))
 (and $x81 $x71)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x250 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x105 (* (/ 1.0 2.0) ?x31)))
 (let ((?x78 (+ (/ 72112.0 3125.0) ?x105)))
 (or (and (< ?x250 ?x78) (< ?x78 (+ ?x91 (/ 1.0 2.0)))) (= ?x78 ?x250))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x136 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x60 (* (/ 1.0 4.0) ?x33)))
 (let ((?x203 (+ (/ 78102.0 3125.0) ?x60)))
 (or (and (< ?x136 ?x203) (< ?x203 (+ ?x126 (/ 1.0 2.0)))) (= ?x203 ?x136))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x268 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x27 (* 1.0 (- ?x155 ?x268))))
(let (($x135 (> (- ?x27) ?x198)))
(let (($x179 (or $x135)))
(and $x179)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u1:e1:coord1:+
; expected status: unsat
; mode 10, abstract input ['8/125'], piece e1:coord1:+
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x249 (+ (* 1.0 eps) 0.0)))
 (let (($x71 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x249) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x249))))
 (let (($x81 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x249) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x249))))
 (and $x81 $x71)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x250 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x105 (* (/ 1.0 2.0) ?x31)))
 (let ((?x78 (+ (/ 72112.0 3125.0) ?x105)))
 (or (and (< ?x250 ?x78) (< ?x78 (+ ?x91 (/ 1.0 2.0)))) (= ?x78 ?x250))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x136 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x60 (* (/ 1.0 4.0) ?x33)))
 (let ((?x203 (+ (/ 78102.0 3125.0) ?x60)))
 (or (and (< ?x136 ?x203) (< ?x203 (+ ?x126 (/ 1.0 2.0)))) (= ?x203 ?x136))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x243 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x266 (* 1.0 (- ?x156 ?x243))))
(let (($x192 (> ?x266 ?x198)))
(let (($x140 (or $x192)))
(and $x140)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:10:u1:e1:coord1:-
; expected status: unsat
; mode 10, abstract input ['8/125'], piece e1:coord1:-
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x249 (+ (* 1.0 eps) 0.0)))
 (let (($x71 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x249) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x249))))
 (let (($x81 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x249) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x249))))
 (and $x81 $x71)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x250 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x105 (* (/ 1.0 2.0) ?x31)))
 (let ((?x78 (+ (/ 72112.0 3125.0) ?x105)))
 (or (and (< ?x250 ?x78) (< ?x78 (+ ?x91 (/ 1.0 2.0)))) (= ?x78 ?x250))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x136 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x60 (* (/ 1.0 4.0) ?x33)))
 (let ((?x203 (+ (/ 78102.0 3125.0) ?x60)))
 (or (and (< ?x136 ?x203) (< ?x203 (+ ?x126 (/ 1.0 2.0)))) (= ?x203 ?x136))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157 $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x243 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x266 (* 1.0 (- ?x156 ?x243))))
(let (($x63 (> (- ?x266) ?x198)))
(let (($x256 (or $x63)))
(and $x256)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:11:u0:e0:coord0:+
; expected status: unsat
; mode 11, abstract input ['4/125'], piece e0:coord0:+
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x146 (+ (* 1.0 eps) 0.0)))
 (let (($x102 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x146) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x146))))
 (let (($x168 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x146) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x146))))
 (and $x168 $x102)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x199 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x202 (* (/ 1.0 2.0) ?x31)))
 (let ((?x191 (+ (/ 36056.0 3125.0) ?x202)))
 (or (and (< ?x199 ?x191) (< ?x191 (+ ?x91 (/ 1.0 2.0)))) (= ?x191 ?x199))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x200 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x150 (* (/ 1.0 4.0) ?x33)))
 (let ((?x14 (+ (/ 39051.0 3125.0) ?x150)))
 (or (and (< ?x200 ?x14) (< ?x14 (+ ?x126 (/ 1.0 2.0)))) (= ?x14 ?x200))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x248 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x268 (* 1.0 (- ?x155 ?x248))))
(let (($x196 (> ?x268 ?x198)))
(let (($x72 (or $x196)))
(and $x72)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:11:u0:e0:coord0:-
; expected status: unsat
; mode 11, abstract input ['4/125'], piece e0:coord0:-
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x146 (+ (* 1.0 eps) 0.0)))
 (let (($x102 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x146) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x146))))
 (let (($x168 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x146) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x146))))
 (and $x168 $x102)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x199 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x202 (* (/ 1.0 2.0) ?x31)))
 (let ((?x191 (+ (/ 36056.0 3125.0) ?x202)))
 (or (and (< ?x199 ?x191) (< ?x191 (+ ?x91 (/ 1.0 2.0)))) (= ?x191 ?x199))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x200 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x150 (* (/ 1.0 4.0) ?x33)))
 (let ((?x14 (+ (/ 39051.0 3125.0) ?x150)))
 (or (and (< ?x200 ?x14) (< ?x14 (+ ?x126 (/ 1.0 2.0)))) (= ?x14 ?x200))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x248 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 9014.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x268 (* 1.0 (- ?x155 ?x248))))
(let (($x262 (> (- ?x268) ?x198)))
(let (($x39 (or $x262)))
(and $x39)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:11:u0:e0:coord1:+
; expected status: unsat
; mode 11, abstract input ['4/125'], piece e0:coord1:+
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x146 (+ (* 1.0 eps) 0.0)))
 (let (($x102 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x146) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x146))))
 (let (($x168 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x146) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x146))))
 (and $x168 $x102)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x199 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x202 (* (/ 1.0 2.0) ?x31)))
 (let ((?x191 (+ (/ 36056.0 3125.0) ?x202)))
 (or (and (< ?x199 ?x191) (< ?x191 (+ ?x91 (/ 1.0 2.0)))) (= ?x191 ?x199))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x200 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x150 (* (/ 1.0 4.0) ?x33)))
 (let ((?x14 (+ (/ 39051.0 3125.0) ?x150)))
 (or (and (< ?x200 ?x14) (< ?x14 (+ ?x126 (/ 1.0 2.0)))) (= ?x14 ?x200))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x263 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x253 (* 1.0 (- ?x156 ?x263))))
(let (($x63 (> ?x253 ?x198)))
(let (($x104 (or $x63)))
(and $x104)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:11:u0:e0:coord1:-
; expected status: unsat
; mode 11, abstract input ['4/125'], piece e0:coord1:-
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x146 (+ (* 1.0 eps) 0.0)))
 (let (($x102 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x146) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x146))))
 (let (($x168 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x146) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x146))))
 (and $x168 $x102)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x199 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x202 (* (/ 1.0 2.0) ?x31)))
 (let ((?x191 (+ (/ 36056.0 3125.0) ?x202)))
 (or (and (< ?x199 ?x191) (< ?x191 (+ ?x91 (/ 1.0 2.0)))) (= ?x191 ?x199))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x200 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x150 (* (/ 1.0 4.0) ?x33)))
 (let ((?x14 (+ (/ 39051.0 3125.0) ?x150)))
 (or (and (< ?x200 ?x14) (< ?x14 (+ ?x126 (/ 1.0 2.0)))) (= ?x14 ?x200))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x263 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 312500.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x253 (* 1.0 (- ?x156 ?x263))))
(let (($x265 (> (- ?x253) ?x198)))
(let (($x106 (or $x265)))
(and $x106)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:11:u1:e0:coord0:+
; expected status: unsat
; mode 11, abstract input ['8/125'], piece e0:coord0:+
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x247 (+ (* 1.0 eps) 0.0)))
 (let (($x176 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x247) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x247))))
 (let (($x75 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x247) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x247))))
 (and $x75 $x176)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x110 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x182 (+ (/ 72112.0 3125.0) ?x175)))
 (or (and (< ?x110 ?x182) (< ?x182 (+ ?x91 (/ 1.0 2.0)))) (= ?x182 ?x110))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x132 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x84 (* (/ 1.0 4.0) ?x33)))
 (let ((?x238 (+ (/ 78102.0 3125.0) ?x84)))
 (or (and (< ?x132 ?x238) (< ?x238 (+ ?x126 (/ 1.0 2.0)))) (= ?x238 ?x132))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x59 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x248 (* 1.0 (- ?x155 ?x59))))
(let (($x194 (> ?x248 ?x198)))
(let (($x251 (or $x194)))
(and $x251)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:11:u1:e0:coord0:-
; expected status: unsat
; mode 11, abstract input ['8/125'], piece e0:coord0:-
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x247 (+ (* 1.0 eps) 0.0)))
 (let (($x176 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x247) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x247))))
 (let (($x75 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x247) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x247))))
 (and $x75 $x176)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x110 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x182 (+ (/ 72112.0 3125.0) ?x175)))
 (or (and (< ?x110 ?x182) (< ?x182 (+ ?x91 (/ 1.0 2.0)))) (= ?x182 ?x110))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x132 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x84 (* (/ 1.0 4.0) ?x33)))
 (let ((?x238 (+ (/ 78102.0 3125.0) ?x84)))
 (or (and (< ?x132 ?x238) (< ?x238 (+ ?x126 (/ 1.0 2.0)))) (= ?x238 ?x132))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x59 (+ (+ 0.0 (* (/ 1.0 2.0) xi0)) (/ 18028.0 78125.0))))
(let ((?x91 (to_real s_e0_k0)))
(let ((?x155 (* (/ 1.0 100.0) ?x91)))
(let ((?x248 (* 1.0 (- ?x155 ?x59))))
(let (($x266 (> (- ?x248) ?x198)))
(let (($x134 (or $x266)))
(and $x134)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:11:u1:e0:coord1:+
; expected status: unsat
; mode 11, abstract input ['8/125'], piece e0:coord1:+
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x247 (+ (* 1.0 eps) 0.0)))
 (let (($x176 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x247) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x247))))
 (let (($x75 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x247) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x247))))
 (and $x75 $x176)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x110 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x182 (+ (/ 72112.0 3125.0) ?x175)))
 (or (and (< ?x110 ?x182) (< ?x182 (+ ?x91 (/ 1.0 2.0)))) (= ?x182 ?x110))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x132 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x84 (* (/ 1.0 4.0) ?x33)))
 (let ((?x238 (+ (/ 78102.0 3125.0) ?x84)))
 (or (and (< ?x132 ?x238) (< ?x238 (+ ?x126 (/ 1.0 2.0)))) (= ?x238 ?x132))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x192 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x256 (* 1.0 (- ?x156 ?x192))))
(let (($x265 (> ?x256 ?x198)))
(let (($x90 (or $x265)))
(and $x90)))))))))
(check-sat)

(reset)
; relcheck query c.acasr.step:11:u1:e0:coord1:-
; expected status: unsat
; mode 11, abstract input ['8/125'], piece e0:coord1:-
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
 (<= (/ 1.0 200.0) eps))
(assert
 (let ((?x247 (+ (* 1.0 eps) 0.0)))
 (let (($x176 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1)) ?x247) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k1)) xi1))) ?x247))))
 (let (($x75 (and (<= (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0)) ?x247) (<= (- (* 1.0 (- (* (/ 1.0 100.0) (to_real c_k0)) xi0))) ?x247))))
 (and $x75 $x176)))))
(assert
 (let ((?x91 (to_real s_e0_k0)))
 (let ((?x110 (- ?x91 (/ 1.0 2.0))))
 (let ((?x31 (to_real c_k0)))
 (let ((?x175 (* (/ 1.0 2.0) ?x31)))
 (let ((?x182 (+ (/ 72112.0 3125.0) ?x175)))
 (or (and (< ?x110 ?x182) (< ?x182 (+ ?x91 (/ 1.0 2.0)))) (= ?x182 ?x110))))))))
(assert
 (let ((?x126 (to_real s_e0_k1)))
 (let ((?x132 (- ?x126 (/ 1.0 2.0))))
 (let ((?x33 (to_real c_k1)))
 (let ((?x84 (* (/ 1.0 4.0) ?x33)))
 (let ((?x238 (+ (/ 78102.0 3125.0) ?x84)))
 (or (and (< ?x132 ?x238) (< ?x238 (+ ?x126 (/ 1.0 2.0)))) (= ?x238 ?x132))))))))
(assert
 (let (($x157 (and (and (>= s_e0_k0 0) (<= s_e0_k0 40)) (and (>= s_e0_k1 0) (<= s_e0_k1 40)))))
 (and $x157)))
(assert
 (let ((?x198 (+ (* 1.0 (+ (+ (/ 1.0 200.0) 0.0) (* (/ 1.0 2.0) eps))) 0.0)))
(let ((?x192 (+ (+ 0.0 (* (/ 1.0 4.0) xi1)) (/ 39051.0 156250.0))))
(let ((?x126 (to_real s_e0_k1)))
(let ((?x156 (* (/ 1.0 100.0) ?x126)))
(let ((?x256 (* 1.0 (- ?x156 ?x192))))
(let (($x27 (> (- ?x256) ?x198)))
(let (($x209 (or $x27)))
(and $x209)))))))))
(check-sat)

