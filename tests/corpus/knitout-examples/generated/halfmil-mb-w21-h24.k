;!knitout-2
;;Carriers: 1 2 3 4 5 6 7 8 9 10
x-stitch-number 101
inhook 1
knit - f21 1
knit - f19 1
knit - f17 1
knit - f15 1
knit - f13 1
knit - f11 1
knit - f9 1
knit - f7 1
knit - f5 1
knit - f3 1
knit - f1 1
knit + f2 1
knit + f4 1
knit + f6 1
knit + f8 1
knit + f10 1
knit + f12 1
knit + f14 1
knit + f16 1
knit + f18 1
knit + f20 1
x-stitch-number 102
knit - f21 1
knit - f20 1
knit - f19 1
knit - f18 1
knit - f17 1
knit - f16 1
knit - f15 1
knit - f14 1
knit - f13 1
knit - f12 1
knit - f11 1
knit - f10 1
knit - f9 1
knit - f8 1
knit - f7 1
knit - f6 1
knit - f5 1
knit - f4 1
knit - f3 1
knit - f2 1
knit - f1 1
releasehook 1
knit + f1 1
knit + f2 1
knit + f3 1
knit + f4 1
knit + f5 1
knit + f6 1
knit + f7 1
knit + f8 1
knit + f9 1
knit + f10 1
knit + f11 1
knit + f12 1
knit + f13 1
knit + f14 1
knit + f15 1
knit + f16 1
knit + f17 1
knit + f18 1
knit + f19 1
knit + f20 1
knit + f21 1
knit - f21 1
knit - f20 1
knit - f19 1
knit - f18 1
knit - f17 1
knit - f16 1
knit - f15 1
knit - f14 1
knit - f13 1
knit - f12 1
knit - f11 1
knit - f10 1
knit - f9 1
knit - f8 1
knit - f7 1
knit - f6 1
knit - f5 1
knit - f4 1
knit - f3 1
knit - f2 1
knit - f1 1
xfer f1 b1
xfer f2 b2
xfer f3 b3
xfer f4 b4
xfer f5 b5
xfer f6 b6
xfer f7 b7
xfer f8 b8
xfer f9 b9
xfer f10 b10
xfer f11 b11
xfer f12 b12
xfer f13 b13
xfer f14 b14
xfer f15 b15
xfer f16 b16
xfer f17 b17
xfer f18 b18
xfer f19 b19
xfer f20 b20
xfer f21 b21
knit + b1 1
knit + b2 1
knit + b3 1
knit + b4 1
knit + b5 1
knit + b6 1
knit + b7 1
knit + b8 1
knit + b9 1
knit + b10 1
knit + b11 1
knit + b12 1
knit + b13 1
knit + b14 1
knit + b15 1
knit + b16 1
knit + b17 1
knit + b18 1
knit + b19 1
knit + b20 1
knit + b21 1
xfer b1 f1
xfer b3 f3
xfer b5 f5
xfer b7 f7
xfer b9 f9
xfer b11 f11
xfer b13 f13
xfer b15 f15
xfer b17 f17
xfer b19 f19
xfer b21 f21
knit - f21 1
knit - b20 1
knit - f19 1
knit - b18 1
knit - f17 1
knit - b16 1
knit - f15 1
knit - b14 1
knit - f13 1
knit - b12 1
knit - f11 1
knit - b10 1
knit - f9 1
knit - b8 1
knit - f7 1
knit - b6 1
knit - f5 1
knit - b4 1
knit - f3 1
knit - b2 1
knit - f1 1
xfer f1 b1
xfer f3 b3
xfer f5 b5
xfer f7 b7
xfer f9 b9
xfer f11 b11
xfer f13 b13
xfer f15 b15
xfer f17 b17
xfer f19 b19
xfer f21 b21
knit + b1 1
knit + b2 1
knit + b3 1
knit + b4 1
knit + b5 1
knit + b6 1
knit + b7 1
knit + b8 1
knit + b9 1
knit + b10 1
knit + b11 1
knit + b12 1
knit + b13 1
knit + b14 1
knit + b15 1
knit + b16 1
knit + b17 1
knit + b18 1
knit + b19 1
knit + b20 1
knit + b21 1
xfer b1 f1
xfer b3 f3
xfer b5 f5
xfer b7 f7
xfer b9 f9
xfer b11 f11
xfer b13 f13
xfer b15 f15
xfer b17 f17
xfer b19 f19
xfer b21 f21
knit - f21 1
knit - b20 1
knit - f19 1
knit - b18 1
knit - f17 1
knit - b16 1
knit - f15 1
knit - b14 1
knit - f13 1
knit - b12 1
knit - f11 1
knit - b10 1
knit - f9 1
knit - b8 1
knit - f7 1
knit - b6 1
knit - f5 1
knit - b4 1
knit - f3 1
knit - b2 1
knit - f1 1
xfer f1 b1
xfer f3 b3
xfer f5 b5
xfer f7 b7
xfer f9 b9
xfer f11 b11
xfer f13 b13
xfer f15 b15
xfer f17 b17
xfer f19 b19
xfer f21 b21
knit + b1 1
knit + b2 1
knit + b3 1
knit + b4 1
knit + b5 1
knit + b6 1
knit + b7 1
knit + b8 1
knit + b9 1
knit + b10 1
knit + b11 1
knit + b12 1
knit + b13 1
knit + b14 1
knit + b15 1
knit + b16 1
knit + b17 1
knit + b18 1
knit + b19 1
knit + b20 1
knit + b21 1
xfer b1 f1
xfer b3 f3
xfer b5 f5
xfer b7 f7
xfer b9 f9
xfer b11 f11
xfer b13 f13
xfer b15 f15
xfer b17 f17
xfer b19 f19
xfer b21 f21
knit - f21 1
knit - b20 1
knit - f19 1
knit - b18 1
knit - f17 1
knit - b16 1
knit - f15 1
knit - b14 1
knit - f13 1
knit - b12 1
knit - f11 1
knit - b10 1
knit - f9 1
knit - b8 1
knit - f7 1
knit - b6 1
knit - f5 1
knit - b4 1
knit - f3 1
knit - b2 1
knit - f1 1
xfer f1 b1
xfer f3 b3
xfer f5 b5
xfer f7 b7
xfer f9 b9
xfer f11 b11
xfer f13 b13
xfer f15 b15
xfer f17 b17
xfer f19 b19
xfer f21 b21
knit + b1 1
knit + b2 1
knit + b3 1
knit + b4 1
knit + b5 1
knit + b6 1
knit + b7 1
knit + b8 1
knit + b9 1
knit + b10 1
knit + b11 1
knit + b12 1
knit + b13 1
knit + b14 1
knit + b15 1
knit + b16 1
knit + b17 1
knit + b18 1
knit + b19 1
knit + b20 1
knit + b21 1
xfer b1 f1
xfer b3 f3
xfer b5 f5
xfer b7 f7
xfer b9 f9
xfer b11 f11
xfer b13 f13
xfer b15 f15
xfer b17 f17
xfer b19 f19
xfer b21 f21
knit - f21 1
knit - b20 1
knit - f19 1
knit - b18 1
knit - f17 1
knit - b16 1
knit - f15 1
knit - b14 1
knit - f13 1
knit - b12 1
knit - f11 1
knit - b10 1
knit - f9 1
knit - b8 1
knit - f7 1
knit - b6 1
knit - f5 1
knit - b4 1
knit - f3 1
knit - b2 1
knit - f1 1
xfer f1 b1
xfer f3 b3
xfer f5 b5
xfer f7 b7
xfer f9 b9
xfer f11 b11
xfer f13 b13
xfer f15 b15
xfer f17 b17
xfer f19 b19
xfer f21 b21
knit + b1 1
knit + b2 1
knit + b3 1
knit + b4 1
knit + b5 1
knit + b6 1
knit + b7 1
knit + b8 1
knit + b9 1
knit + b10 1
knit + b11 1
knit + b12 1
knit + b13 1
knit + b14 1
knit + b15 1
knit + b16 1
knit + b17 1
knit + b18 1
knit + b19 1
knit + b20 1
knit + b21 1
xfer b1 f1
xfer b3 f3
xfer b5 f5
xfer b7 f7
xfer b9 f9
xfer b11 f11
xfer b13 f13
xfer b15 f15
xfer b17 f17
xfer b19 f19
xfer b21 f21
knit - f21 1
knit - b20 1
knit - f19 1
knit - b18 1
knit - f17 1
knit - b16 1
knit - f15 1
knit - b14 1
knit - f13 1
knit - b12 1
knit - f11 1
knit - b10 1
knit - f9 1
knit - b8 1
knit - f7 1
knit - b6 1
knit - f5 1
knit - b4 1
knit - f3 1
knit - b2 1
knit - f1 1
xfer f1 b1
xfer f3 b3
xfer f5 b5
xfer f7 b7
xfer f9 b9
xfer f11 b11
xfer f13 b13
xfer f15 b15
xfer f17 b17
xfer f19 b19
xfer f21 b21
knit + b1 1
knit + b2 1
knit + b3 1
knit + b4 1
knit + b5 1
knit + b6 1
knit + b7 1
knit + b8 1
knit + b9 1
knit + b10 1
knit + b11 1
knit + b12 1
knit + b13 1
knit + b14 1
knit + b15 1
knit + b16 1
knit + b17 1
knit + b18 1
knit + b19 1
knit + b20 1
knit + b21 1
xfer b1 f1
xfer b3 f3
xfer b5 f5
xfer b7 f7
xfer b9 f9
xfer b11 f11
xfer b13 f13
xfer b15 f15
xfer b17 f17
xfer b19 f19
xfer b21 f21
knit - f21 1
knit - b20 1
knit - f19 1
knit - b18 1
knit - f17 1
knit - b16 1
knit - f15 1
knit - b14 1
knit - f13 1
knit - b12 1
knit - f11 1
knit - b10 1
knit - f9 1
knit - b8 1
knit - f7 1
knit - b6 1
knit - f5 1
knit - b4 1
knit - f3 1
knit - b2 1
knit - f1 1
xfer f1 b1
xfer f3 b3
xfer f5 b5
xfer f7 b7
xfer f9 b9
xfer f11 b11
xfer f13 b13
xfer f15 b15
xfer f17 b17
xfer f19 b19
xfer f21 b21
knit + b1 1
knit + b2 1
knit + b3 1
knit + b4 1
knit + b5 1
knit + b6 1
knit + b7 1
knit + b8 1
knit + b9 1
knit + b10 1
knit + b11 1
knit + b12 1
knit + b13 1
knit + b14 1
knit + b15 1
knit + b16 1
knit + b17 1
knit + b18 1
knit + b19 1
knit + b20 1
knit + b21 1
xfer b1 f1
xfer b3 f3
xfer b5 f5
xfer b7 f7
xfer b9 f9
xfer b11 f11
xfer b13 f13
xfer b15 f15
xfer b17 f17
xfer b19 f19
xfer b21 f21
knit - f21 1
knit - b20 1
knit - f19 1
knit - b18 1
knit - f17 1
knit - b16 1
knit - f15 1
knit - b14 1
knit - f13 1
knit - b12 1
knit - f11 1
knit - b10 1
knit - f9 1
knit - b8 1
knit - f7 1
knit - b6 1
knit - f5 1
knit - b4 1
knit - f3 1
knit - b2 1
knit - f1 1
xfer f1 b1
xfer f3 b3
xfer f5 b5
xfer f7 b7
xfer f9 b9
xfer f11 b11
xfer f13 b13
xfer f15 b15
xfer f17 b17
xfer f19 b19
xfer f21 b21
knit + b1 1
knit + b2 1
knit + b3 1
knit + b4 1
knit + b5 1
knit + b6 1
knit + b7 1
knit + b8 1
knit + b9 1
knit + b10 1
knit + b11 1
knit + b12 1
knit + b13 1
knit + b14 1
knit + b15 1
knit + b16 1
knit + b17 1
knit + b18 1
knit + b19 1
knit + b20 1
knit + b21 1
xfer b1 f1
xfer b3 f3
xfer b5 f5
xfer b7 f7
xfer b9 f9
xfer b11 f11
xfer b13 f13
xfer b15 f15
xfer b17 f17
xfer b19 f19
xfer b21 f21
knit - f21 1
knit - b20 1
knit - f19 1
knit - b18 1
knit - f17 1
knit - b16 1
knit - f15 1
knit - b14 1
knit - f13 1
knit - b12 1
knit - f11 1
knit - b10 1
knit - f9 1
knit - b8 1
knit - f7 1
knit - b6 1
knit - f5 1
knit - b4 1
knit - f3 1
knit - b2 1
knit - f1 1
xfer f1 b1
xfer f3 b3
xfer f5 b5
xfer f7 b7
xfer f9 b9
xfer f11 b11
xfer f13 b13
xfer f15 b15
xfer f17 b17
xfer f19 b19
xfer f21 b21
knit + b1 1
knit + b2 1
knit + b3 1
knit + b4 1
knit + b5 1
knit + b6 1
knit + b7 1
knit + b8 1
knit + b9 1
knit + b10 1
knit + b11 1
knit + b12 1
knit + b13 1
knit + b14 1
knit + b15 1
knit + b16 1
knit + b17 1
knit + b18 1
knit + b19 1
knit + b20 1
knit + b21 1
xfer b1 f1
xfer b3 f3
xfer b5 f5
xfer b7 f7
xfer b9 f9
xfer b11 f11
xfer b13 f13
xfer b15 f15
xfer b17 f17
xfer b19 f19
xfer b21 f21
knit - f21 1
knit - b20 1
knit - f19 1
knit - b18 1
knit - f17 1
knit - b16 1
knit - f15 1
knit - b14 1
knit - f13 1
knit - b12 1
knit - f11 1
knit - b10 1
knit - f9 1
knit - b8 1
knit - f7 1
knit - b6 1
knit - f5 1
knit - b4 1
knit - f3 1
knit - b2 1
knit - f1 1
xfer f1 b1
xfer f3 b3
xfer f5 b5
xfer f7 b7
xfer f9 b9
xfer f11 b11
xfer f13 b13
xfer f15 b15
xfer f17 b17
xfer f19 b19
xfer f21 b21
knit + b1 1
knit + b2 1
knit + b3 1
knit + b4 1
knit + b5 1
knit + b6 1
knit + b7 1
knit + b8 1
knit + b9 1
knit + b10 1
knit + b11 1
knit + b12 1
knit + b13 1
knit + b14 1
knit + b15 1
knit + b16 1
knit + b17 1
knit + b18 1
knit + b19 1
knit + b20 1
knit + b21 1
xfer b1 f1
xfer b3 f3
xfer b5 f5
xfer b7 f7
xfer b9 f9
xfer b11 f11
xfer b13 f13
xfer b15 f15
xfer b17 f17
xfer b19 f19
xfer b21 f21
knit - f21 1
knit - b20 1
knit - f19 1
knit - b18 1
knit - f17 1
knit - b16 1
knit - f15 1
knit - b14 1
knit - f13 1
knit - b12 1
knit - f11 1
knit - b10 1
knit - f9 1
knit - b8 1
knit - f7 1
knit - b6 1
knit - f5 1
knit - b4 1
knit - f3 1
knit - b2 1
knit - f1 1
xfer f1 b1
xfer f3 b3
xfer f5 b5
xfer f7 b7
xfer f9 b9
xfer f11 b11
xfer f13 b13
xfer f15 b15
xfer f17 b17
xfer f19 b19
xfer f21 b21
knit + b1 1
knit + b2 1
knit + b3 1
knit + b4 1
knit + b5 1
knit + b6 1
knit + b7 1
knit + b8 1
knit + b9 1
knit + b10 1
knit + b11 1
knit + b12 1
knit + b13 1
knit + b14 1
knit + b15 1
knit + b16 1
knit + b17 1
knit + b18 1
knit + b19 1
knit + b20 1
knit + b21 1
xfer b1 f1
xfer b3 f3
xfer b5 f5
xfer b7 f7
xfer b9 f9
xfer b11 f11
xfer b13 f13
xfer b15 f15
xfer b17 f17
xfer b19 f19
xfer b21 f21
knit - f21 1
knit - b20 1
knit - f19 1
knit - b18 1
knit - f17 1
knit - b16 1
knit - f15 1
knit - b14 1
knit - f13 1
knit - b12 1
knit - f11 1
knit - b10 1
knit - f9 1
knit - b8 1
knit - f7 1
knit - b6 1
knit - f5 1
knit - b4 1
knit - f3 1
knit - b2 1
knit - f1 1
xfer f1 b1
xfer f3 b3
xfer f5 b5
xfer f7 b7
xfer f9 b9
xfer f11 b11
xfer f13 b13
xfer f15 b15
xfer f17 b17
xfer f19 b19
xfer f21 b21
knit + b1 1
knit + b2 1
knit + b3 1
knit + b4 1
knit + b5 1
knit + b6 1
knit + b7 1
knit + b8 1
knit + b9 1
knit + b10 1
knit + b11 1
knit + b12 1
knit + b13 1
knit + b14 1
knit + b15 1
knit + b16 1
knit + b17 1
knit + b18 1
knit + b19 1
knit + b20 1
knit + b21 1
xfer b1 f1
xfer b3 f3
xfer b5 f5
xfer b7 f7
xfer b9 f9
xfer b11 f11
xfer b13 f13
xfer b15 f15
xfer b17 f17
xfer b19 f19
xfer b21 f21
knit - f21 1
knit - b20 1
knit - f19 1
knit - b18 1
knit - f17 1
knit - b16 1
knit - f15 1
knit - b14 1
knit - f13 1
knit - b12 1
knit - f11 1
knit - b10 1
knit - f9 1
knit - b8 1
knit - f7 1
knit - b6 1
knit - f5 1
knit - b4 1
knit - f3 1
knit - b2 1
knit - f1 1
xfer b2 f2
xfer b4 f4
xfer b6 f6
xfer b8 f8
xfer b10 f10
xfer b12 f12
xfer b14 f14
xfer b16 f16
xfer b18 f18
xfer b20 f20
outhook 1
drop f1
drop f2
drop f3
drop f4
drop f5
drop f6
drop f7
drop f8
drop f9
drop f10
drop f11
drop f12
drop f13
drop f14
drop f15
drop f16
drop f17
drop f18
drop f19
drop f20
drop f21
