;!knitout-2
;;Carriers: 1 2 3 4 5 6 7 8 9 10
inhook 5
x-stitch-number 67
tuck - f21 5
tuck - f19 5
tuck - f17 5
tuck - f15 5
tuck - f13 5
tuck - f11 5
tuck - f9 5
tuck - f7 5
tuck - f5 5
tuck - f3 5
tuck - f1 5
tuck + f2 5
tuck + f4 5
tuck + f6 5
tuck + f8 5
tuck + f10 5
tuck + f12 5
tuck + f14 5
tuck + f16 5
tuck + f18 5
tuck + f20 5
miss + f21 5
x-stitch-number 68
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
releasehook 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
inhook 3
knit + f1 3
knit + f2 3
knit + f3 3
knit + f4 3
knit + f5 3
knit + f6 3
knit + f7 3
knit + f8 3
knit + f9 3
knit + f10 3
knit + f11 3
knit + f12 3
knit + f13 3
knit + f14 3
knit + f15 3
knit + f16 3
knit + f17 3
knit + f18 3
knit + f19 3
knit + f20 3
knit + f21 3
releasehook 3
knit - f21 3
knit - f20 3
knit - f19 3
knit - f18 3
knit - f17 3
knit - f16 3
knit - f15 3
knit - f14 3
knit - f13 3
knit - f12 3
knit - f11 3
knit - f10 3
knit - f9 3
knit - f8 3
knit - f7 3
knit - f6 3
knit - f5 3
knit - f4 3
knit - f3 3
knit - f2 3
knit - f1 3
knit + f1 3
knit + f2 3
knit + f3 3
knit + f4 3
knit + f5 3
knit + f6 3
knit + f7 3
knit + f8 3
knit + f9 3
knit + f10 3
knit + f11 3
knit + f12 3
knit + f13 3
knit + f14 3
knit + f15 3
knit + f16 3
knit + f17 3
knit + f18 3
knit + f19 3
knit + f20 3
knit + f21 3
knit + f1 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
split - f6 b6 5
rack -1
xfer f6 b7
xfer f7 b8
xfer f8 b9
xfer f9 b10
xfer f10 b11
rack 0
xfer b6 f6
xfer b7 f7
xfer b8 f8
xfer b9 f9
xfer b10 f10
xfer b11 f11
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
split - f8 b8 5
rack -1
xfer f8 b9
xfer f9 b10
xfer f10 b11
xfer f11 b12
rack 0
xfer b8 f8
xfer b9 f9
xfer b10 f10
xfer b11 f11
xfer b12 f12
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
split - f14 b14 5
rack -1
xfer f14 b15
xfer f15 b16
xfer f16 b17
xfer f17 b18
xfer f18 b19
rack 0
xfer b14 f14
xfer b15 f15
xfer b16 f16
xfer b17 f17
xfer b18 f18
xfer b19 f19
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
split - f16 b16 5
rack -1
xfer f16 b17
xfer f17 b18
xfer f18 b19
xfer f19 b20
rack 0
xfer b16 f16
xfer b17 f17
xfer b18 f18
xfer b19 f19
xfer b20 f20
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit - f21 3
knit + f20 3
knit + f21 3
knit - f21 3
knit - f20 3
knit - f19 3
knit + f18 3
knit + f19 3
knit + f20 3
knit + f21 3
knit - f21 3
knit - f20 3
knit - f19 3
knit - f18 3
knit - f17 3
knit - f16 3
knit - f15 3
knit - f14 3
knit - f13 3
knit + f12 3
knit + f13 3
knit + f14 3
knit + f15 3
split - f16 b16 3
rack 1
xfer f16 b15
xfer f15 b14
xfer f14 b13
xfer f13 b12
xfer f12 b11
rack 0
xfer b16 f16
xfer b15 f15
xfer b14 f14
xfer b13 f13
xfer b12 f12
xfer b11 f11
knit - f15 3
knit - f14 3
knit - f13 3
knit - f12 3
knit - f11 3
knit + f10 3
knit + f11 3
knit + f12 3
knit + f13 3
split - f14 b14 3
rack 1
xfer f14 b13
xfer f13 b12
xfer f12 b11
xfer f11 b10
rack 0
xfer b14 f14
xfer b13 f13
xfer b12 f12
xfer b11 f11
xfer b10 f10
knit - f13 3
knit - f12 3
knit - f11 3
knit - f10 3
knit - f9 3
knit - f8 3
knit - f7 3
knit - f6 3
knit - f5 3
knit + f4 3
knit + f5 3
knit + f6 3
knit + f7 3
split - f8 b8 3
rack 1
xfer f8 b7
xfer f7 b6
xfer f6 b5
xfer f5 b4
xfer f4 b3
rack 0
xfer b8 f8
xfer b7 f7
xfer b6 f6
xfer b5 f5
xfer b4 f4
xfer b3 f3
knit - f7 3
knit - f6 3
knit - f5 3
knit - f4 3
knit - f3 3
knit + f2 3
knit + f3 3
knit + f4 3
knit + f5 3
split - f6 b6 3
rack 1
xfer f6 b5
xfer f5 b4
xfer f4 b3
xfer f3 b2
rack 0
xfer b6 f6
xfer b5 f5
xfer b4 f4
xfer b3 f3
xfer b2 f2
knit - f5 3
knit - f4 3
knit - f3 3
knit - f2 3
knit - f1 3
knit + f1 3
knit + f2 3
knit + f3 3
knit + f4 3
knit + f5 3
knit + f6 3
knit + f7 3
knit + f8 3
knit + f9 3
knit + f10 3
knit + f11 3
knit + f12 3
knit + f13 3
knit + f14 3
knit + f15 3
knit + f16 3
knit + f17 3
knit + f18 3
knit + f19 3
knit + f20 3
knit + f21 3
knit + f1 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
split - f6 b6 5
rack -1
xfer f6 b7
xfer f7 b8
xfer f8 b9
xfer f9 b10
xfer f10 b11
rack 0
xfer b6 f6
xfer b7 f7
xfer b8 f8
xfer b9 f9
xfer b10 f10
xfer b11 f11
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
split - f8 b8 5
rack -1
xfer f8 b9
xfer f9 b10
xfer f10 b11
xfer f11 b12
rack 0
xfer b8 f8
xfer b9 f9
xfer b10 f10
xfer b11 f11
xfer b12 f12
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
split - f14 b14 5
rack -1
xfer f14 b15
xfer f15 b16
xfer f16 b17
xfer f17 b18
xfer f18 b19
rack 0
xfer b14 f14
xfer b15 f15
xfer b16 f16
xfer b17 f17
xfer b18 f18
xfer b19 f19
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
split - f16 b16 5
rack -1
xfer f16 b17
xfer f17 b18
xfer f18 b19
xfer f19 b20
rack 0
xfer b16 f16
xfer b17 f17
xfer b18 f18
xfer b19 f19
xfer b20 f20
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit - f21 3
knit + f20 3
knit + f21 3
knit - f21 3
knit - f20 3
knit - f19 3
knit + f18 3
knit + f19 3
knit + f20 3
knit + f21 3
knit - f21 3
knit - f20 3
knit - f19 3
knit - f18 3
knit - f17 3
knit - f16 3
knit - f15 3
knit - f14 3
knit - f13 3
knit + f12 3
knit + f13 3
knit + f14 3
knit + f15 3
split - f16 b16 3
rack 1
xfer f16 b15
xfer f15 b14
xfer f14 b13
xfer f13 b12
xfer f12 b11
rack 0
xfer b16 f16
xfer b15 f15
xfer b14 f14
xfer b13 f13
xfer b12 f12
xfer b11 f11
knit - f15 3
knit - f14 3
knit - f13 3
knit - f12 3
knit - f11 3
knit + f10 3
knit + f11 3
knit + f12 3
knit + f13 3
split - f14 b14 3
rack 1
xfer f14 b13
xfer f13 b12
xfer f12 b11
xfer f11 b10
rack 0
xfer b14 f14
xfer b13 f13
xfer b12 f12
xfer b11 f11
xfer b10 f10
knit - f13 3
knit - f12 3
knit - f11 3
knit - f10 3
knit - f9 3
knit - f8 3
knit - f7 3
knit - f6 3
knit - f5 3
knit + f4 3
knit + f5 3
knit + f6 3
knit + f7 3
split - f8 b8 3
rack 1
xfer f8 b7
xfer f7 b6
xfer f6 b5
xfer f5 b4
xfer f4 b3
rack 0
xfer b8 f8
xfer b7 f7
xfer b6 f6
xfer b5 f5
xfer b4 f4
xfer b3 f3
knit - f7 3
knit - f6 3
knit - f5 3
knit - f4 3
knit - f3 3
knit + f2 3
knit + f3 3
knit + f4 3
knit + f5 3
split - f6 b6 3
rack 1
xfer f6 b5
xfer f5 b4
xfer f4 b3
xfer f3 b2
rack 0
xfer b6 f6
xfer b5 f5
xfer b4 f4
xfer b3 f3
xfer b2 f2
knit - f5 3
knit - f4 3
knit - f3 3
knit - f2 3
knit - f1 3
knit + f1 3
knit + f2 3
knit + f3 3
knit + f4 3
knit + f5 3
knit + f6 3
knit + f7 3
knit + f8 3
knit + f9 3
knit + f10 3
knit + f11 3
knit + f12 3
knit + f13 3
knit + f14 3
knit + f15 3
knit + f16 3
knit + f17 3
knit + f18 3
knit + f19 3
knit + f20 3
knit + f21 3
outhook 3
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
knit - f21 5
knit - f20 5
knit - f19 5
knit - f18 5
knit - f17 5
knit - f16 5
knit - f15 5
knit - f14 5
knit - f13 5
knit - f12 5
knit - f11 5
knit - f10 5
knit - f9 5
knit - f8 5
knit - f7 5
knit - f6 5
knit - f5 5
knit - f4 5
knit - f3 5
knit - f2 5
knit - f1 5
knit + f1 5
knit + f2 5
knit + f3 5
knit + f4 5
knit + f5 5
knit + f6 5
knit + f7 5
knit + f8 5
knit + f9 5
knit + f10 5
knit + f11 5
knit + f12 5
knit + f13 5
knit + f14 5
knit + f15 5
knit + f16 5
knit + f17 5
knit + f18 5
knit + f19 5
knit + f20 5
knit + f21 5
outhook 5
