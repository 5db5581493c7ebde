; Bifa grid symbols: 8 rules, compiled by bifa::grids::compileToClips. Do not edit.
(deftemplate segment
  (slot id (type INTEGER))
  (slot INPUT (type SYMBOL))
  (slot HEADX (type NUMBER))
  (slot HEADY (type NUMBER))
  (slot TAILX (type NUMBER))
  (slot TAILY (type NUMBER))
  (slot STRKN (type INTEGER))
  (slot MAXX (type NUMBER))
  (slot MAXY (type NUMBER))
  (slot NTH (type INTEGER))
  (slot LENGX (type NUMBER))
  (slot LENGY (type NUMBER))
  (slot HEAD (type SYMBOL))
  (slot TAIL (type SYMBOL))
  (slot BEFORE1 (type SYMBOL))
  (slot NEXT1 (type SYMBOL))
  (slot BEFORE2 (type SYMBOL))
  (slot NEXT2 (type SYMBOL)))
(deftemplate conclusion
  (slot segment (type INTEGER))
  (slot style (type SYMBOL))
  (slot rule (type STRING)))

; r1: grid symbols, row 1 -> A1e
(defrule symbols-r1
  (segment (id ?id) (INPUT A1) (HEAD B1H|B1B|B1T))
  =>
  (assert (conclusion (segment ?id) (style A1e) (rule "r1"))))

; r2: grid symbols, row 2 -> A1f
(defrule symbols-r2
  (segment (id ?id) (INPUT A1) (HEAD ~B1H&~B1B&~B1T) (TAIL ?TAIL&:(or (eq ?TAIL NULL) (not (eq ?TAIL A1T)))))
  =>
  (assert (conclusion (segment ?id) (style A1f) (rule "r2"))))

; r3: grid symbols, row 3 -> B1h
(defrule symbols-r3
  (segment (id ?id) (INPUT B1) (LENGY ?LENGY&:(< ?LENGY 133)) (HEAD ~NULL&~A1T) (TAIL ~NULL&~A1H&~A1T))
  =>
  (assert (conclusion (segment ?id) (style B1h) (rule "r3"))))

; r4: grid symbols, row 4 -> B1d
(defrule symbols-r4
  (segment (id ?id) (INPUT B1) (BEFORE1 C1|C2) (NEXT2 ~B1))
  =>
  (assert (conclusion (segment ?id) (style B1d) (rule "r4"))))

; r5: grid symbols, row 5 -> B1c
(defrule symbols-r5
  (segment (id ?id) (INPUT B1) (HEAD ?HEAD&:(and (or (eq ?HEAD B1H) (eq ?HEAD B1B) (eq ?HEAD B1T)) (not (eq ?HEAD B1T)))))
  =>
  (assert (conclusion (segment ?id) (style B1c) (rule "r5"))))

; r6: grid symbols, row 6 -> D1f
(defrule symbols-r6
  (segment (id ?id) (INPUT D1) (HEAD ~C1T&~C2T) (NEXT1 ~F3))
  =>
  (assert (conclusion (segment ?id) (style D1f) (rule "r6"))))

; r7: grid symbols, row 7 -> C1b
(defrule symbols-r7
  (segment (id ?id) (INPUT C1) (BEFORE1 NULL) (NEXT1 NULL) (BEFORE2 NULL) (NEXT2 NULL))
  =>
  (assert (conclusion (segment ?id) (style C1b) (rule "r7"))))

; r8: grid symbols, row 8 -> A1h
(defrule symbols-r8
  (segment (id ?id) (INPUT A1|B1) (BEFORE1 A1) (NEXT1 A1))
  =>
  (assert (conclusion (segment ?id) (style A1h) (rule "r8"))))
