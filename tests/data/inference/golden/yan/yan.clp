; Bifa grid yan: 87 rules, compiled by bifa::grids::compileToClips. Do not edit.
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

; r1: grid yan, row 1 -> A1g
(defrule yan-r1
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(< ?LENGX 50)))
  =>
  (assert (conclusion (segment ?id) (style A1g) (rule "r1"))))

; r2: grid yan, row 2 -> A1c
(defrule yan-r2
  (segment (id ?id) (INPUT A1) (STRKN ?STRKN&:(< ?STRKN 4)) (LENGX ?LENGX&:(>= ?LENGX 150)) (HEAD NULL) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style A1c) (rule "r2"))))

; r3: grid yan, row 3 -> A1b
(defrule yan-r3
  (segment (id ?id) (INPUT A1) (STRKN ?STRKN&:(and (>= ?STRKN 4) (< ?STRKN 15))) (LENGX ?LENGX&:(>= ?LENGX 150)) (HEAD NULL) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style A1b) (rule "r3"))))

; r4: grid yan, row 4 -> A1a
(defrule yan-r4
  (segment (id ?id) (INPUT A1) (STRKN ?STRKN&:(>= ?STRKN 15)) (LENGX ?LENGX&:(>= ?LENGX 150)) (HEAD NULL) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style A1a) (rule "r4"))))

; r5: grid yan, row 5 -> A1h
(defrule yan-r5
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(and (>= ?LENGX 50) (< ?LENGX 150))) (HEAD NULL) (TAIL NULL) (BEFORE1 A1) (NEXT1 A1))
  =>
  (assert (conclusion (segment ?id) (style A1h) (rule "r5"))))

; r6: grid yan, row 6 -> A1k
(defrule yan-r6
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(and (>= ?LENGX 50) (< ?LENGX 150))) (HEAD NULL) (TAIL NULL) (BEFORE1 C1))
  =>
  (assert (conclusion (segment ?id) (style A1k) (rule "r6"))))

; r7: grid yan, row 7 -> A1a
(defrule yan-r7
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(and (>= ?LENGX 100) (< ?LENGX 150))) (HEAD NULL) (TAIL NULL) (BEFORE1 ~A1&~C1))
  =>
  (assert (conclusion (segment ?id) (style A1a) (rule "r7"))))

; r8: grid yan, row 8 -> A1i
(defrule yan-r8
  (segment (id ?id) (INPUT A1) (HEADY ?HEADY&:(< ?HEADY 100)) (LENGX ?LENGX&:(and (>= ?LENGX 50) (< ?LENGX 100))) (HEAD NULL) (TAIL NULL) (BEFORE1 ~A1&~C1))
  =>
  (assert (conclusion (segment ?id) (style A1i) (rule "r8"))))

; r9: grid yan, row 9 -> A1i
(defrule yan-r9
  (segment (id ?id) (INPUT A1) (HEADY ?HEADY&:(>= ?HEADY 100)) (STRKN ?STRKN&:(>= ?STRKN 12)) (LENGX ?LENGX&:(and (>= ?LENGX 50) (< ?LENGX 100))) (HEAD NULL) (TAIL NULL) (BEFORE1 ~A1&~C1))
  =>
  (assert (conclusion (segment ?id) (style A1i) (rule "r9"))))

; r10: grid yan, row 10 -> A1f
(defrule yan-r10
  (segment (id ?id) (INPUT A1) (HEADY ?HEADY&:(>= ?HEADY 100)) (STRKN ?STRKN&:(< ?STRKN 12)) (LENGX ?LENGX&:(and (>= ?LENGX 50) (< ?LENGX 100))) (HEAD NULL) (TAIL NULL) (BEFORE1 ~A1&~C1))
  =>
  (assert (conclusion (segment ?id) (style A1f) (rule "r10"))))

; r11: grid yan, row 11 -> A1a
(defrule yan-r11
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(and (>= ?LENGX 100) (< ?LENGX 150))) (HEAD NULL) (TAIL NULL) (BEFORE1 A1) (NEXT1 ~A1))
  =>
  (assert (conclusion (segment ?id) (style A1a) (rule "r11"))))

; r12: grid yan, row 12 -> A1i
(defrule yan-r12
  (segment (id ?id) (INPUT A1) (HEADY ?HEADY&:(< ?HEADY 100)) (LENGX ?LENGX&:(and (>= ?LENGX 50) (< ?LENGX 100))) (HEAD NULL) (TAIL NULL) (BEFORE1 A1) (NEXT1 ~A1))
  =>
  (assert (conclusion (segment ?id) (style A1i) (rule "r12"))))

; r13: grid yan, row 13 -> A1i
(defrule yan-r13
  (segment (id ?id) (INPUT A1) (HEADY ?HEADY&:(>= ?HEADY 100)) (STRKN ?STRKN&:(>= ?STRKN 12)) (LENGX ?LENGX&:(and (>= ?LENGX 50) (< ?LENGX 100))) (HEAD NULL) (TAIL NULL) (BEFORE1 A1) (NEXT1 ~A1))
  =>
  (assert (conclusion (segment ?id) (style A1i) (rule "r13"))))

; r14: grid yan, row 14 -> A1f
(defrule yan-r14
  (segment (id ?id) (INPUT A1) (HEADY ?HEADY&:(>= ?HEADY 100)) (STRKN ?STRKN&:(< ?STRKN 12)) (LENGX ?LENGX&:(and (>= ?LENGX 50) (< ?LENGX 100))) (HEAD NULL) (TAIL NULL) (BEFORE1 A1) (NEXT1 ~A1))
  =>
  (assert (conclusion (segment ?id) (style A1f) (rule "r14"))))

; r15: grid yan, row 15 -> A1e
(defrule yan-r15
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(>= ?LENGX 50)) (HEAD ~NULL&~C1T) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style A1e) (rule "r15"))))

; r16: grid yan, row 16 -> A1d
(defrule yan-r16
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(>= ?LENGX 50)) (HEAD C1T) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style A1d) (rule "r16"))))

; r17: grid yan, row 17 -> A1g
(defrule yan-r17
  (segment (id ?id) (INPUT A1) (STRKN ?STRKN&:(>= ?STRKN 15)) (LENGX ?LENGX&:(>= ?LENGX 50)) (TAIL B1H|F5H) (BEFORE1 B1|F5) (NEXT1 B1|F5))
  =>
  (assert (conclusion (segment ?id) (style A1g) (rule "r17"))))

; r18: grid yan, row 18 -> A1j
(defrule yan-r18
  (segment (id ?id) (INPUT A1) (STRKN ?STRKN&:(< ?STRKN 15)) (LENGX ?LENGX&:(>= ?LENGX 50)) (TAIL B1H|F5H) (BEFORE1 B1|F5) (NEXT1 B1|F5))
  =>
  (assert (conclusion (segment ?id) (style A1j) (rule "r18"))))

; r19: grid yan, row 19 -> A1d
(defrule yan-r19
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(>= ?LENGX 50)) (HEAD NULL) (TAIL B1H|F5H) (BEFORE1 ~B1&~F5))
  =>
  (assert (conclusion (segment ?id) (style A1d) (rule "r19"))))

; r20: grid yan, row 20 -> A1j
(defrule yan-r20
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(>= ?LENGX 50)) (HEAD ~NULL) (TAIL B1H|F5H) (BEFORE1 ~B1&~F5))
  =>
  (assert (conclusion (segment ?id) (style A1j) (rule "r20"))))

; r21: grid yan, row 21 -> A1d
(defrule yan-r21
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(>= ?LENGX 50)) (HEAD NULL) (TAIL B1H|F5H) (BEFORE1 B1|F5) (NEXT1 ~B1&~F5))
  =>
  (assert (conclusion (segment ?id) (style A1d) (rule "r21"))))

; r22: grid yan, row 22 -> A1j
(defrule yan-r22
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(>= ?LENGX 50)) (HEAD ~NULL) (TAIL B1H|F5H) (BEFORE1 B1|F5) (NEXT1 ~B1&~F5))
  =>
  (assert (conclusion (segment ?id) (style A1j) (rule "r22"))))

; r23: grid yan, row 23 -> A1d
(defrule yan-r23
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(>= ?LENGX 50)) (HEAD NULL) (TAIL ~NULL&~B1H&~F5H))
  =>
  (assert (conclusion (segment ?id) (style A1d) (rule "r23"))))

; r24: grid yan, row 24 -> A1d
(defrule yan-r24
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(>= ?LENGX 50)) (HEAD C1T) (TAIL E1B))
  =>
  (assert (conclusion (segment ?id) (style A1d) (rule "r24"))))

; r25: grid yan, row 25 -> A1f
(defrule yan-r25
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(>= ?LENGX 50)) (HEAD B1T|F5T) (TAIL B1T|F5T))
  =>
  (assert (conclusion (segment ?id) (style A1f) (rule "r25"))))

; r26: grid yan, row 26 -> A1j
(defrule yan-r26
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(>= ?LENGX 50)) (HEAD ~NULL&~C1T&~B1T&~F5T) (TAIL ~NULL&~B1H&~F5H))
  =>
  (assert (conclusion (segment ?id) (style A1j) (rule "r26"))))

; r27: grid yan, row 27 -> A1j
(defrule yan-r27
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(>= ?LENGX 50)) (HEAD C1T) (TAIL ~NULL&~B1H&~F5H&~E1B))
  =>
  (assert (conclusion (segment ?id) (style A1j) (rule "r27"))))

; r28: grid yan, row 28 -> A1j
(defrule yan-r28
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(>= ?LENGX 50)) (HEAD B1T|F5T) (TAIL ~NULL&~B1H&~F5H&~B1T&~F5T))
  =>
  (assert (conclusion (segment ?id) (style A1j) (rule "r28"))))

; r29: grid yan, row 29 -> B1g
(defrule yan-r29
  (segment (id ?id) (INPUT B1) (NEXT1 F3))
  =>
  (assert (conclusion (segment ?id) (style B1g) (rule "r29"))))

; r30: grid yan, row 30 -> B1f
(defrule yan-r30
  (segment (id ?id) (INPUT B1) (LENGY ?LENGY&:(< ?LENGY 120)) (HEAD A1T) (NEXT1 ~F3))
  =>
  (assert (conclusion (segment ?id) (style B1f) (rule "r30"))))

; r31: grid yan, row 31 -> B1i
(defrule yan-r31
  (segment (id ?id) (INPUT B1) (LENGY ?LENGY&:(>= ?LENGY 120)) (HEAD A1T) (NEXT1 ~F3))
  =>
  (assert (conclusion (segment ?id) (style B1i) (rule "r31"))))

; r32: grid yan, row 32 -> B1e
(defrule yan-r32
  (segment (id ?id) (INPUT B1) (HEAD ~A1T) (TAIL A1H|A1B) (NEXT1 A1) (NEXT2 B1|F5))
  =>
  (assert (conclusion (segment ?id) (style B1e) (rule "r32"))))

; r33: grid yan, row 33 -> B1j
(defrule yan-r33
  (segment (id ?id) (INPUT B1) (HEAD ~A1T) (TAIL ~A1H&~A1B) (BEFORE1 A1) (NEXT1 A1))
  =>
  (assert (conclusion (segment ?id) (style B1j) (rule "r33"))))

; r34: grid yan, row 34 -> B1j
(defrule yan-r34
  (segment (id ?id) (INPUT B1) (HEAD ~A1T) (TAIL A1H|A1B) (BEFORE1 A1) (NEXT1 A1) (NEXT2 ~B1&~F5))
  =>
  (assert (conclusion (segment ?id) (style B1j) (rule "r34"))))

; r35: grid yan, row 35 -> B1a
(defrule yan-r35
  (segment (id ?id) (INPUT B1) (HEAD ~A1T) (TAIL ~A1H&~A1B) (BEFORE1 ~A1) (NEXT1 A1))
  =>
  (assert (conclusion (segment ?id) (style B1a) (rule "r35"))))

; r36: grid yan, row 36 -> B1a
(defrule yan-r36
  (segment (id ?id) (INPUT B1) (HEAD ~A1T) (TAIL A1H|A1B) (BEFORE1 ~A1) (NEXT1 A1) (NEXT2 ~B1&~F5))
  =>
  (assert (conclusion (segment ?id) (style B1a) (rule "r36"))))

; r37: grid yan, row 37 -> B1a
(defrule yan-r37
  (segment (id ?id) (INPUT B1) (LENGY ?LENGY&:(< ?LENGY 133)) (HEAD ~A1T) (TAIL NULL) (NEXT1 ~A1&~F3))
  =>
  (assert (conclusion (segment ?id) (style B1a) (rule "r37"))))

; r38: grid yan, row 38 -> B1c
(defrule yan-r38
  (segment (id ?id) (INPUT B1) (LENGY ?LENGY&:(< ?LENGY 133)) (HEAD NULL) (TAIL ~NULL) (NEXT1 ~A1&~F3))
  =>
  (assert (conclusion (segment ?id) (style B1c) (rule "r38"))))

; r39: grid yan, row 39 -> B1h
(defrule yan-r39
  (segment (id ?id) (INPUT B1) (LENGY ?LENGY&:(< ?LENGY 133)) (HEAD ~NULL&~A1T) (TAIL ~NULL) (NEXT1 ~A1&~F3))
  =>
  (assert (conclusion (segment ?id) (style B1h) (rule "r39"))))

; r40: grid yan, row 40 -> B1g
(defrule yan-r40
  (segment (id ?id) (INPUT B1) (STRKN ?STRKN) (NTH ?NTH) (LENGY ?LENGY&:(and (>= ?LENGY 133) (< ?LENGY 200))) (HEAD ~A1T) (NEXT1 ~A1&~F3))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style B1g) (rule "r40"))))

; r41: grid yan, row 41 -> B1d
(defrule yan-r41
  (segment (id ?id) (INPUT B1) (STRKN ?STRKN) (NTH ?NTH) (LENGY ?LENGY&:(>= ?LENGY 133)) (HEAD ~A1T) (BEFORE1 C1|C2) (NEXT1 ~A1&~F3))
  (test (<> ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style B1d) (rule "r41"))))

; r42: grid yan, row 42 -> B1a
(defrule yan-r42
  (segment (id ?id) (INPUT B1) (STRKN ?STRKN) (NTH ?NTH) (LENGY ?LENGY&:(and (>= ?LENGY 133) (< ?LENGY 200))) (HEAD ~A1T) (BEFORE1 ~C1&~C2) (NEXT1 ~A1&~F3))
  (test (<> ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style B1a) (rule "r42"))))

; r43: grid yan, row 43 -> B1b
(defrule yan-r43
  (segment (id ?id) (INPUT B1) (STRKN ?STRKN&:(< ?STRKN 10)) (NTH ?NTH) (LENGY ?LENGY&:(>= ?LENGY 200)) (HEAD ~A1T) (NEXT1 ~A1&~F3))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style B1b) (rule "r43"))))

; r44: grid yan, row 44 -> B1g
(defrule yan-r44
  (segment (id ?id) (INPUT B1) (STRKN ?STRKN&:(>= ?STRKN 10)) (NTH ?NTH) (LENGY ?LENGY&:(>= ?LENGY 200)) (HEAD ~A1T) (NEXT1 ~A1&~F3))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style B1g) (rule "r44"))))

; r45: grid yan, row 45 -> B1a
(defrule yan-r45
  (segment (id ?id) (INPUT B1) (HEADX ?HEADX&:(or (>= ?HEADX 250) (< ?HEADX 150))) (STRKN ?STRKN) (NTH ?NTH) (LENGY ?LENGY&:(>= ?LENGY 200)) (HEAD ~A1T) (BEFORE1 ~C1&~C2) (NEXT1 ~A1&~F3))
  (test (<> ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style B1a) (rule "r45"))))

; r46: grid yan, row 46 -> B1b
(defrule yan-r46
  (segment (id ?id) (INPUT B1) (HEADX ?HEADX&:(and (>= ?HEADX 150) (< ?HEADX 250))) (STRKN ?STRKN) (NTH ?NTH) (LENGY ?LENGY&:(>= ?LENGY 200)) (HEAD ~A1T) (BEFORE1 ~C1&~C2) (NEXT1 ~A1&~F3))
  (test (<> ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style B1b) (rule "r46"))))

; r47: grid yan, row 47 -> C1a
(defrule yan-r47
  (segment (id ?id) (INPUT C1) (TAILY ?TAILY&:(>= ?TAILY 230)) (STRKN ?STRKN&:(< ?STRKN 12)) (BEFORE1 ~A1))
  =>
  (assert (conclusion (segment ?id) (style C1a) (rule "r47"))))

; r48: grid yan, row 48 -> C1a
(defrule yan-r48
  (segment (id ?id) (INPUT C1) (TAILY ?TAILY&:(>= ?TAILY 230)) (STRKN ?STRKN&:(< ?STRKN 12)) (BEFORE1 A1) (NEXT1 ~F3))
  =>
  (assert (conclusion (segment ?id) (style C1a) (rule "r48"))))

; r49: grid yan, row 49 -> C1f
(defrule yan-r49
  (segment (id ?id) (INPUT C1) (TAILY ?TAILY&:(>= ?TAILY 230)) (STRKN ?STRKN&:(< ?STRKN 12)) (BEFORE1 A1) (NEXT1 F3))
  =>
  (assert (conclusion (segment ?id) (style C1f) (rule "r49"))))

; r50: grid yan, row 50 -> C1f
(defrule yan-r50
  (segment (id ?id) (INPUT C1) (TAILY ?TAILY&:(< ?TAILY 230)) (STRKN ?STRKN&:(< ?STRKN 12)) (BEFORE1 A1) (NEXT1 A1))
  =>
  (assert (conclusion (segment ?id) (style C1f) (rule "r50"))))

; r51: grid yan, row 51 -> C1b
(defrule yan-r51
  (segment (id ?id) (INPUT C1) (TAILY ?TAILY&:(< ?TAILY 230)) (STRKN ?STRKN&:(< ?STRKN 12)) (BEFORE1 ~A1))
  =>
  (assert (conclusion (segment ?id) (style C1b) (rule "r51"))))

; r52: grid yan, row 52 -> C1b
(defrule yan-r52
  (segment (id ?id) (INPUT C1) (TAILY ?TAILY&:(< ?TAILY 230)) (STRKN ?STRKN&:(< ?STRKN 12)) (BEFORE1 A1) (NEXT1 ~A1))
  =>
  (assert (conclusion (segment ?id) (style C1b) (rule "r52"))))

; r53: grid yan, row 53 -> C1a
(defrule yan-r53
  (segment (id ?id) (INPUT C1) (HEADX ?HEADX&:(< ?HEADX 200)) (STRKN ?STRKN&:(>= ?STRKN 12)) (BEFORE1 E1) (NEXT1 A1))
  =>
  (assert (conclusion (segment ?id) (style C1a) (rule "r53"))))

; r54: grid yan, row 54 -> C1g
(defrule yan-r54
  (segment (id ?id) (INPUT C1) (HEADX ?HEADX&:(>= ?HEADX 200)) (STRKN ?STRKN&:(>= ?STRKN 12)) (BEFORE1 E1) (NEXT1 A1))
  =>
  (assert (conclusion (segment ?id) (style C1g) (rule "r54"))))

; r55: grid yan, row 55 -> C1e
(defrule yan-r55
  (segment (id ?id) (INPUT C1) (STRKN ?STRKN&:(>= ?STRKN 12)) (BEFORE1 ~E1) (NEXT1 A1))
  =>
  (assert (conclusion (segment ?id) (style C1e) (rule "r55"))))

; r56: grid yan, row 56 -> C1c
(defrule yan-r56
  (segment (id ?id) (INPUT C1) (STRKN ?STRKN&:(>= ?STRKN 12)) (NEXT1 B1) (NEXT2 E1))
  =>
  (assert (conclusion (segment ?id) (style C1c) (rule "r56"))))

; r57: grid yan, row 57 -> C1d
(defrule yan-r57
  (segment (id ?id) (INPUT C1) (STRKN ?STRKN&:(>= ?STRKN 12)) (NEXT1 B1) (NEXT2 ~E1))
  =>
  (assert (conclusion (segment ?id) (style C1d) (rule "r57"))))

; r58: grid yan, row 58 -> C1d
(defrule yan-r58
  (segment (id ?id) (INPUT C1) (STRKN ?STRKN&:(>= ?STRKN 12)) (NEXT1 ~A1&~B1))
  =>
  (assert (conclusion (segment ?id) (style C1d) (rule "r58"))))

; r59: grid yan, row 59 -> C2a
(defrule yan-r59
  (segment (id ?id) (INPUT C2))
  =>
  (assert (conclusion (segment ?id) (style C2a) (rule "r59"))))

; r60: grid yan, row 60 -> C3a
(defrule yan-r60
  (segment (id ?id) (INPUT C3) (STRKN ?STRKN&:(<> ?STRKN 5)))
  =>
  (assert (conclusion (segment ?id) (style C3a) (rule "r60"))))

; r61: grid yan, row 61 -> C3b
(defrule yan-r61
  (segment (id ?id) (INPUT C3) (STRKN ?STRKN&:(= ?STRKN 5)))
  =>
  (assert (conclusion (segment ?id) (style C3b) (rule "r61"))))

; r62: grid yan, row 62 -> D1a
(defrule yan-r62
  (segment (id ?id) (INPUT D1) (STRKN ?STRKN&:(>= ?STRKN 2)) (NTH ?NTH) (LENGX ?LENGX&:(>= ?LENGX 155)) (HEAD ~NULL))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1a) (rule "r62"))))

; r63: grid yan, row 63 -> D1j
(defrule yan-r63
  (segment (id ?id) (INPUT D1) (STRKN ?STRKN&:(< ?STRKN 2)) (NTH ?NTH) (LENGX ?LENGX&:(>= ?LENGX 155)) (HEAD ~NULL))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1j) (rule "r63"))))

; r64: grid yan, row 64 -> D1e
(defrule yan-r64
  (segment (id ?id) (INPUT D1) (STRKN ?STRKN) (NTH ?NTH) (LENGX ?LENGX&:(< ?LENGX 155)) (HEAD ~NULL))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1e) (rule "r64"))))

; r65: grid yan, row 65 -> D1b
(defrule yan-r65
  (segment (id ?id) (INPUT D1) (HEADY ?HEADY&:(< ?HEADY 200)) (STRKN ?STRKN) (NTH ?NTH) (HEAD NULL))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1b) (rule "r65"))))

; r66: grid yan, row 66 -> D1c
(defrule yan-r66
  (segment (id ?id) (INPUT D1) (HEADY ?HEADY&:(>= ?HEADY 200)) (STRKN ?STRKN&:(< ?STRKN 10)) (NTH ?NTH) (HEAD NULL))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1c) (rule "r66"))))

; r67: grid yan, row 67 -> D1d
(defrule yan-r67
  (segment (id ?id) (INPUT D1) (HEADY ?HEADY&:(>= ?HEADY 200)) (STRKN ?STRKN&:(>= ?STRKN 10)) (NTH ?NTH) (HEAD NULL))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1d) (rule "r67"))))

; r68: grid yan, row 68 -> D1f
(defrule yan-r68
  (segment (id ?id) (INPUT D1) (STRKN ?STRKN) (NTH ?NTH) (HEAD ~C1T&~C2T) (NEXT1 ~F3))
  (test (<> ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1f) (rule "r68"))))

; r69: grid yan, row 69 -> D1g
(defrule yan-r69
  (segment (id ?id) (INPUT D1) (STRKN ?STRKN) (NTH ?NTH) (HEAD C1T|C2T) (NEXT1 ~F3))
  (test (<> ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1g) (rule "r69"))))

; r70: grid yan, row 70 -> D1h
(defrule yan-r70
  (segment (id ?id) (INPUT D1) (STRKN ?STRKN) (NTH ?NTH) (BEFORE1 C1) (NEXT1 F3))
  (test (<> ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1h) (rule "r70"))))

; r71: grid yan, row 71 -> D1i
(defrule yan-r71
  (segment (id ?id) (INPUT D1) (STRKN ?STRKN) (NTH ?NTH) (BEFORE1 ~C1) (NEXT1 F3))
  (test (<> ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1i) (rule "r71"))))

; r72: grid yan, row 72 -> E1a
(defrule yan-r72
  (segment (id ?id) (INPUT E1) (STRKN ?STRKN&:(>= ?STRKN 10)) (NTH ?NTH&:(= ?NTH 1)))
  =>
  (assert (conclusion (segment ?id) (style E1a) (rule "r72"))))

; r73: grid yan, row 73 -> E1b
(defrule yan-r73
  (segment (id ?id) (INPUT E1) (STRKN ?STRKN) (NTH ?NTH))
  (test (and (<> ?NTH 1) (<> ?NTH ?STRKN)))
  =>
  (assert (conclusion (segment ?id) (style E1b) (rule "r73"))))

; r74: grid yan, row 74 -> E1c
(defrule yan-r74
  (segment (id ?id) (INPUT E1) (STRKN ?STRKN&:(< ?STRKN 10)) (NTH ?NTH&:(= ?NTH 1)))
  =>
  (assert (conclusion (segment ?id) (style E1c) (rule "r74"))))

; r75: grid yan, row 75 -> E1c
(defrule yan-r75
  (segment (id ?id) (INPUT E1) (STRKN ?STRKN) (NTH ?NTH))
  (test (and (= ?NTH ?STRKN) (<> ?NTH 1)))
  =>
  (assert (conclusion (segment ?id) (style E1c) (rule "r75"))))

; r76: grid yan, row 76 -> B2a
(defrule yan-r76
  (segment (id ?id) (INPUT B2))
  =>
  (assert (conclusion (segment ?id) (style B2a) (rule "r76"))))

; r77: grid yan, row 77 -> E2a
(defrule yan-r77
  (segment (id ?id) (INPUT E2))
  =>
  (assert (conclusion (segment ?id) (style E2a) (rule "r77"))))

; r78: grid yan, row 78 -> E3a
(defrule yan-r78
  (segment (id ?id) (INPUT E3))
  =>
  (assert (conclusion (segment ?id) (style E3a) (rule "r78"))))

; r79: grid yan, row 79 -> E4a
(defrule yan-r79
  (segment (id ?id) (INPUT E4))
  =>
  (assert (conclusion (segment ?id) (style E4a) (rule "r79"))))

; r80: grid yan, row 80 -> F1a
(defrule yan-r80
  (segment (id ?id) (INPUT F1))
  =>
  (assert (conclusion (segment ?id) (style F1a) (rule "r80"))))

; r81: grid yan, row 81 -> F2a
(defrule yan-r81
  (segment (id ?id) (INPUT F2))
  =>
  (assert (conclusion (segment ?id) (style F2a) (rule "r81"))))

; r82: grid yan, row 82 -> F3a
(defrule yan-r82
  (segment (id ?id) (INPUT F3))
  =>
  (assert (conclusion (segment ?id) (style F3a) (rule "r82"))))

; r83: grid yan, row 83 -> F4a
(defrule yan-r83
  (segment (id ?id) (INPUT F4))
  =>
  (assert (conclusion (segment ?id) (style F4a) (rule "r83"))))

; r84: grid yan, row 84 -> F5a
(defrule yan-r84
  (segment (id ?id) (INPUT F5))
  =>
  (assert (conclusion (segment ?id) (style F5a) (rule "r84"))))

; r85: grid yan, row 85 -> G1a
(defrule yan-r85
  (segment (id ?id) (INPUT G1))
  =>
  (assert (conclusion (segment ?id) (style G1a) (rule "r85"))))

; r86: grid yan, row 86 -> H1a
(defrule yan-r86
  (segment (id ?id) (INPUT H1) (STRKN ?STRKN&:(< ?STRKN 10)))
  =>
  (assert (conclusion (segment ?id) (style H1a) (rule "r86"))))

; r87: grid yan, row 87 -> H1b
(defrule yan-r87
  (segment (id ?id) (INPUT H1) (STRKN ?STRKN&:(>= ?STRKN 10)))
  =>
  (assert (conclusion (segment ?id) (style H1b) (rule "r87"))))
