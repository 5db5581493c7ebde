; Bifa grid relational: 8 rules, compiled by bifa::grids::compileToClips. Do not edit.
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

; r1: grid relational, row 1 -> B1a
(defrule relational-r1
  (segment (id ?id) (INPUT B1) (STRKN ?STRKN) (NTH ?NTH) (LENGY ?LENGY&:(>= ?LENGY 200)) (BEFORE1 ~C1) (NEXT1 ~F3))
  (test (<> ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style B1a) (rule "r1"))))

; r2: grid relational, row 2 -> B1b
(defrule relational-r2
  (segment (id ?id) (INPUT B1) (STRKN ?STRKN&:(< ?STRKN 10)) (NTH ?NTH) (LENGY ?LENGY&:(>= ?LENGY 200)))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style B1b) (rule "r2"))))

; r3: grid relational, row 3 -> B1g
(defrule relational-r3
  (segment (id ?id) (INPUT B1) (STRKN ?STRKN) (NTH ?NTH) (LENGY ?LENGY&:(and (>= ?LENGY 133) (< ?LENGY 200))))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style B1g) (rule "r3"))))

; r4: grid relational, row 4 -> E1a
(defrule relational-r4
  (segment (id ?id) (INPUT E1) (STRKN ?STRKN&:(>= ?STRKN 10)) (NTH ?NTH&:(= ?NTH 1)))
  =>
  (assert (conclusion (segment ?id) (style E1a) (rule "r4"))))

; r5: grid relational, row 5 -> E1b
(defrule relational-r5
  (segment (id ?id) (INPUT E1) (STRKN ?STRKN) (NTH ?NTH))
  (test (and (<> ?NTH 1) (<> ?NTH ?STRKN)))
  =>
  (assert (conclusion (segment ?id) (style E1b) (rule "r5"))))

; r6: grid relational, row 6 -> E1c
(defrule relational-r6
  (segment (id ?id) (INPUT E1) (STRKN ?STRKN&:(< ?STRKN 10)) (NTH ?NTH&:(= ?NTH 1)))
  =>
  (assert (conclusion (segment ?id) (style E1c) (rule "r6"))))

; r7: grid relational, row 7 -> E1c
(defrule relational-r7
  (segment (id ?id) (INPUT E1) (STRKN ?STRKN) (NTH ?NTH))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style E1c) (rule "r7"))))

; r8: grid relational, row 8 -> D1a
(defrule relational-r8
  (segment (id ?id) (INPUT D1) (MAXY ?MAXY) (NTH ?NTH) (LENGX ?LENGX) (LENGY ?LENGY))
  (test (and (<= ?NTH ?MAXY) (= ?LENGX ?LENGY)))
  =>
  (assert (conclusion (segment ?id) (style D1a) (rule "r8"))))
