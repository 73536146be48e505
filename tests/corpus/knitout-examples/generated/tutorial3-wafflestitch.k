;!knitout-2
;;Carriers: 1 2 3 4 5 6 7 8
;;Machine: SWGXYZ
;;Gauge: 15
inhook 6
tuck - f40 6
tuck - b38 6
tuck - b36 6
tuck - f34 6
tuck - b32 6
tuck - b30 6
tuck - f28 6
tuck - b26 6
tuck - b24 6
tuck - f22 6
tuck - b20 6
tuck - b18 6
tuck - f16 6
tuck - b14 6
tuck - b12 6
tuck - f10 6
tuck - b8 6
tuck - b6 6
tuck - f4 6
tuck - b2 6
tuck + f1 6
tuck + b3 6
tuck + b5 6
tuck + f7 6
tuck + b9 6
tuck + b11 6
tuck + f13 6
tuck + b15 6
tuck + b17 6
tuck + f19 6
tuck + b21 6
tuck + b23 6
tuck + f25 6
tuck + b27 6
tuck + b29 6
tuck + f31 6
tuck + b33 6
tuck + b35 6
tuck + f37 6
tuck + b39 6
releasehook 6
knit - f40 6
knit - b39 6
knit - b38 6
knit - f37 6
knit - b36 6
knit - b35 6
knit - f34 6
knit - b33 6
knit - b32 6
knit - f31 6
knit - b30 6
knit - b29 6
knit - f28 6
knit - b27 6
knit - b26 6
knit - f25 6
knit - b24 6
knit - b23 6
knit - f22 6
knit - b21 6
knit - b20 6
knit - f19 6
knit - b18 6
knit - b17 6
knit - f16 6
knit - b15 6
knit - b14 6
knit - f13 6
knit - b12 6
knit - b11 6
knit - f10 6
knit - b9 6
knit - b8 6
knit - f7 6
knit - b6 6
knit - b5 6
knit - f4 6
knit - b3 6
knit - b2 6
knit - f1 6
knit + f1 6
knit + b2 6
knit + b3 6
knit + f4 6
knit + b5 6
knit + b6 6
knit + f7 6
knit + b8 6
knit + b9 6
knit + f10 6
knit + b11 6
knit + b12 6
knit + f13 6
knit + b14 6
knit + b15 6
knit + f16 6
knit + b17 6
knit + b18 6
knit + f19 6
knit + b20 6
knit + b21 6
knit + f22 6
knit + b23 6
knit + b24 6
knit + f25 6
knit + b26 6
knit + b27 6
knit + f28 6
knit + b29 6
knit + b30 6
knit + f31 6
knit + b32 6
knit + b33 6
knit + f34 6
knit + b35 6
knit + b36 6
knit + f37 6
knit + b38 6
knit + b39 6
knit + f40 6
xfer b39 f39
xfer b38 f38
xfer b36 f36
xfer b35 f35
xfer b33 f33
xfer b32 f32
xfer b30 f30
xfer b29 f29
xfer b27 f27
xfer b26 f26
xfer b24 f24
xfer b23 f23
xfer b21 f21
xfer b20 f20
xfer b18 f18
xfer b17 f17
xfer b15 f15
xfer b14 f14
xfer b12 f12
xfer b11 f11
xfer b9 f9
xfer b8 f8
xfer b6 f6
xfer b5 f5
xfer b3 f3
xfer b2 f2
knit - f40 6
knit - f39 6
knit - f38 6
knit - f37 6
knit - f36 6
knit - f35 6
knit - f34 6
knit - f33 6
knit - f32 6
knit - f31 6
knit - f30 6
knit - f29 6
knit - f28 6
knit - f27 6
knit - f26 6
knit - f25 6
knit - f24 6
knit - f23 6
knit - f22 6
knit - f21 6
knit - f20 6
knit - f19 6
knit - f18 6
knit - f17 6
knit - f16 6
knit - f15 6
knit - f14 6
knit - f13 6
knit - f12 6
knit - f11 6
knit - f10 6
knit - f9 6
knit - f8 6
knit - f7 6
knit - f6 6
knit - f5 6
knit - f4 6
knit - f3 6
knit - f2 6
knit - f1 6
knit + f1 6
knit + f2 6
knit + f3 6
knit + f4 6
knit + f5 6
knit + f6 6
knit + f7 6
knit + f8 6
knit + f9 6
knit + f10 6
knit + f11 6
knit + f12 6
knit + f13 6
knit + f14 6
knit + f15 6
knit + f16 6
knit + f17 6
knit + f18 6
knit + f19 6
knit + f20 6
knit + f21 6
knit + f22 6
knit + f23 6
knit + f24 6
knit + f25 6
knit + f26 6
knit + f27 6
knit + f28 6
knit + f29 6
knit + f30 6
knit + f31 6
knit + f32 6
knit + f33 6
knit + f34 6
knit + f35 6
knit + f36 6
knit + f37 6
knit + f38 6
knit + f39 6
knit + f40 6
xfer f39 b39
xfer f38 b38
xfer f36 b36
xfer f35 b35
xfer f33 b33
xfer f32 b32
xfer f30 b30
xfer f29 b29
xfer f27 b27
xfer f26 b26
xfer f24 b24
xfer f23 b23
xfer f21 b21
xfer f20 b20
xfer f18 b18
xfer f17 b17
xfer f15 b15
xfer f14 b14
xfer f12 b12
xfer f11 b11
xfer f9 b9
xfer f8 b8
xfer f6 b6
xfer f5 b5
xfer f3 b3
xfer f2 b2
knit - f40 6
knit - b39 6
knit - b38 6
knit - f37 6
knit - b36 6
knit - b35 6
knit - f34 6
knit - b33 6
knit - b32 6
knit - f31 6
knit - b30 6
knit - b29 6
knit - f28 6
knit - b27 6
knit - b26 6
knit - f25 6
knit - b24 6
knit - b23 6
knit - f22 6
knit - b21 6
knit - b20 6
knit - f19 6
knit - b18 6
knit - b17 6
knit - f16 6
knit - b15 6
knit - b14 6
knit - f13 6
knit - b12 6
knit - b11 6
knit - f10 6
knit - b9 6
knit - b8 6
knit - f7 6
knit - b6 6
knit - b5 6
knit - f4 6
knit - b3 6
knit - b2 6
knit - f1 6
knit + f1 6
knit + b2 6
knit + b3 6
knit + f4 6
knit + b5 6
knit + b6 6
knit + f7 6
knit + b8 6
knit + b9 6
knit + f10 6
knit + b11 6
knit + b12 6
knit + f13 6
knit + b14 6
knit + b15 6
knit + f16 6
knit + b17 6
knit + b18 6
knit + f19 6
knit + b20 6
knit + b21 6
knit + f22 6
knit + b23 6
knit + b24 6
knit + f25 6
knit + b26 6
knit + b27 6
knit + f28 6
knit + b29 6
knit + b30 6
knit + f31 6
knit + b32 6
knit + b33 6
knit + f34 6
knit + b35 6
knit + b36 6
knit + f37 6
knit + b38 6
knit + b39 6
knit + f40 6
xfer b39 f39
xfer b38 f38
xfer b36 f36
xfer b35 f35
xfer b33 f33
xfer b32 f32
xfer b30 f30
xfer b29 f29
xfer b27 f27
xfer b26 f26
xfer b24 f24
xfer b23 f23
xfer b21 f21
xfer b20 f20
xfer b18 f18
xfer b17 f17
xfer b15 f15
xfer b14 f14
xfer b12 f12
xfer b11 f11
xfer b9 f9
xfer b8 f8
xfer b6 f6
xfer b5 f5
xfer b3 f3
xfer b2 f2
knit - f40 6
knit - f39 6
knit - f38 6
knit - f37 6
knit - f36 6
knit - f35 6
knit - f34 6
knit - f33 6
knit - f32 6
knit - f31 6
knit - f30 6
knit - f29 6
knit - f28 6
knit - f27 6
knit - f26 6
knit - f25 6
knit - f24 6
knit - f23 6
knit - f22 6
knit - f21 6
knit - f20 6
knit - f19 6
knit - f18 6
knit - f17 6
knit - f16 6
knit - f15 6
knit - f14 6
knit - f13 6
knit - f12 6
knit - f11 6
knit - f10 6
knit - f9 6
knit - f8 6
knit - f7 6
knit - f6 6
knit - f5 6
knit - f4 6
knit - f3 6
knit - f2 6
knit - f1 6
knit + f1 6
knit + f2 6
knit + f3 6
knit + f4 6
knit + f5 6
knit + f6 6
knit + f7 6
knit + f8 6
knit + f9 6
knit + f10 6
knit + f11 6
knit + f12 6
knit + f13 6
knit + f14 6
knit + f15 6
knit + f16 6
knit + f17 6
knit + f18 6
knit + f19 6
knit + f20 6
knit + f21 6
knit + f22 6
knit + f23 6
knit + f24 6
knit + f25 6
knit + f26 6
knit + f27 6
knit + f28 6
knit + f29 6
knit + f30 6
knit + f31 6
knit + f32 6
knit + f33 6
knit + f34 6
knit + f35 6
knit + f36 6
knit + f37 6
knit + f38 6
knit + f39 6
knit + f40 6
xfer f39 b39
xfer f38 b38
xfer f36 b36
xfer f35 b35
xfer f33 b33
xfer f32 b32
xfer f30 b30
xfer f29 b29
xfer f27 b27
xfer f26 b26
xfer f24 b24
xfer f23 b23
xfer f21 b21
xfer f20 b20
xfer f18 b18
xfer f17 b17
xfer f15 b15
xfer f14 b14
xfer f12 b12
xfer f11 b11
xfer f9 b9
xfer f8 b8
xfer f6 b6
xfer f5 b5
xfer f3 b3
xfer f2 b2
knit - f40 6
knit - b39 6
knit - b38 6
knit - f37 6
knit - b36 6
knit - b35 6
knit - f34 6
knit - b33 6
knit - b32 6
knit - f31 6
knit - b30 6
knit - b29 6
knit - f28 6
knit - b27 6
knit - b26 6
knit - f25 6
knit - b24 6
knit - b23 6
knit - f22 6
knit - b21 6
knit - b20 6
knit - f19 6
knit - b18 6
knit - b17 6
knit - f16 6
knit - b15 6
knit - b14 6
knit - f13 6
knit - b12 6
knit - b11 6
knit - f10 6
knit - b9 6
knit - b8 6
knit - f7 6
knit - b6 6
knit - b5 6
knit - f4 6
knit - b3 6
knit - b2 6
knit - f1 6
knit + f1 6
knit + b2 6
knit + b3 6
knit + f4 6
knit + b5 6
knit + b6 6
knit + f7 6
knit + b8 6
knit + b9 6
knit + f10 6
knit + b11 6
knit + b12 6
knit + f13 6
knit + b14 6
knit + b15 6
knit + f16 6
knit + b17 6
knit + b18 6
knit + f19 6
knit + b20 6
knit + b21 6
knit + f22 6
knit + b23 6
knit + b24 6
knit + f25 6
knit + b26 6
knit + b27 6
knit + f28 6
knit + b29 6
knit + b30 6
knit + f31 6
knit + b32 6
knit + b33 6
knit + f34 6
knit + b35 6
knit + b36 6
knit + f37 6
knit + b38 6
knit + b39 6
knit + f40 6
xfer b39 f39
xfer b38 f38
xfer b36 f36
xfer b35 f35
xfer b33 f33
xfer b32 f32
xfer b30 f30
xfer b29 f29
xfer b27 f27
xfer b26 f26
xfer b24 f24
xfer b23 f23
xfer b21 f21
xfer b20 f20
xfer b18 f18
xfer b17 f17
xfer b15 f15
xfer b14 f14
xfer b12 f12
xfer b11 f11
xfer b9 f9
xfer b8 f8
xfer b6 f6
xfer b5 f5
xfer b3 f3
xfer b2 f2
knit - f40 6
knit - f39 6
knit - f38 6
knit - f37 6
knit - f36 6
knit - f35 6
knit - f34 6
knit - f33 6
knit - f32 6
knit - f31 6
knit - f30 6
knit - f29 6
knit - f28 6
knit - f27 6
knit - f26 6
knit - f25 6
knit - f24 6
knit - f23 6
knit - f22 6
knit - f21 6
knit - f20 6
knit - f19 6
knit - f18 6
knit - f17 6
knit - f16 6
knit - f15 6
knit - f14 6
knit - f13 6
knit - f12 6
knit - f11 6
knit - f10 6
knit - f9 6
knit - f8 6
knit - f7 6
knit - f6 6
knit - f5 6
knit - f4 6
knit - f3 6
knit - f2 6
knit - f1 6
knit + f1 6
knit + f2 6
knit + f3 6
knit + f4 6
knit + f5 6
knit + f6 6
knit + f7 6
knit + f8 6
knit + f9 6
knit + f10 6
knit + f11 6
knit + f12 6
knit + f13 6
knit + f14 6
knit + f15 6
knit + f16 6
knit + f17 6
knit + f18 6
knit + f19 6
knit + f20 6
knit + f21 6
knit + f22 6
knit + f23 6
knit + f24 6
knit + f25 6
knit + f26 6
knit + f27 6
knit + f28 6
knit + f29 6
knit + f30 6
knit + f31 6
knit + f32 6
knit + f33 6
knit + f34 6
knit + f35 6
knit + f36 6
knit + f37 6
knit + f38 6
knit + f39 6
knit + f40 6
xfer f39 b39
xfer f38 b38
xfer f36 b36
xfer f35 b35
xfer f33 b33
xfer f32 b32
xfer f30 b30
xfer f29 b29
xfer f27 b27
xfer f26 b26
xfer f24 b24
xfer f23 b23
xfer f21 b21
xfer f20 b20
xfer f18 b18
xfer f17 b17
xfer f15 b15
xfer f14 b14
xfer f12 b12
xfer f11 b11
xfer f9 b9
xfer f8 b8
xfer f6 b6
xfer f5 b5
xfer f3 b3
xfer f2 b2
knit - f40 6
knit - b39 6
knit - b38 6
knit - f37 6
knit - b36 6
knit - b35 6
knit - f34 6
knit - b33 6
knit - b32 6
knit - f31 6
knit - b30 6
knit - b29 6
knit - f28 6
knit - b27 6
knit - b26 6
knit - f25 6
knit - b24 6
knit - b23 6
knit - f22 6
knit - b21 6
knit - b20 6
knit - f19 6
knit - b18 6
knit - b17 6
knit - f16 6
knit - b15 6
knit - b14 6
knit - f13 6
knit - b12 6
knit - b11 6
knit - f10 6
knit - b9 6
knit - b8 6
knit - f7 6
knit - b6 6
knit - b5 6
knit - f4 6
knit - b3 6
knit - b2 6
knit - f1 6
knit + f1 6
knit + b2 6
knit + b3 6
knit + f4 6
knit + b5 6
knit + b6 6
knit + f7 6
knit + b8 6
knit + b9 6
knit + f10 6
knit + b11 6
knit + b12 6
knit + f13 6
knit + b14 6
knit + b15 6
knit + f16 6
knit + b17 6
knit + b18 6
knit + f19 6
knit + b20 6
knit + b21 6
knit + f22 6
knit + b23 6
knit + b24 6
knit + f25 6
knit + b26 6
knit + b27 6
knit + f28 6
knit + b29 6
knit + b30 6
knit + f31 6
knit + b32 6
knit + b33 6
knit + f34 6
knit + b35 6
knit + b36 6
knit + f37 6
knit + b38 6
knit + b39 6
knit + f40 6
xfer b39 f39
xfer b38 f38
xfer b36 f36
xfer b35 f35
xfer b33 f33
xfer b32 f32
xfer b30 f30
xfer b29 f29
xfer b27 f27
xfer b26 f26
xfer b24 f24
xfer b23 f23
xfer b21 f21
xfer b20 f20
xfer b18 f18
xfer b17 f17
xfer b15 f15
xfer b14 f14
xfer b12 f12
xfer b11 f11
xfer b9 f9
xfer b8 f8
xfer b6 f6
xfer b5 f5
xfer b3 f3
xfer b2 f2
knit - f40 6
knit - f39 6
knit - f38 6
knit - f37 6
knit - f36 6
knit - f35 6
knit - f34 6
knit - f33 6
knit - f32 6
knit - f31 6
knit - f30 6
knit - f29 6
knit - f28 6
knit - f27 6
knit - f26 6
knit - f25 6
knit - f24 6
knit - f23 6
knit - f22 6
knit - f21 6
knit - f20 6
knit - f19 6
knit - f18 6
knit - f17 6
knit - f16 6
knit - f15 6
knit - f14 6
knit - f13 6
knit - f12 6
knit - f11 6
knit - f10 6
knit - f9 6
knit - f8 6
knit - f7 6
knit - f6 6
knit - f5 6
knit - f4 6
knit - f3 6
knit - f2 6
knit - f1 6
knit + f1 6
knit + f2 6
knit + f3 6
knit + f4 6
knit + f5 6
knit + f6 6
knit + f7 6
knit + f8 6
knit + f9 6
knit + f10 6
knit + f11 6
knit + f12 6
knit + f13 6
knit + f14 6
knit + f15 6
knit + f16 6
knit + f17 6
knit + f18 6
knit + f19 6
knit + f20 6
knit + f21 6
knit + f22 6
knit + f23 6
knit + f24 6
knit + f25 6
knit + f26 6
knit + f27 6
knit + f28 6
knit + f29 6
knit + f30 6
knit + f31 6
knit + f32 6
knit + f33 6
knit + f34 6
knit + f35 6
knit + f36 6
knit + f37 6
knit + f38 6
knit + f39 6
knit + f40 6
xfer f39 b39
xfer f38 b38
xfer f36 b36
xfer f35 b35
xfer f33 b33
xfer f32 b32
xfer f30 b30
xfer f29 b29
xfer f27 b27
xfer f26 b26
xfer f24 b24
xfer f23 b23
xfer f21 b21
xfer f20 b20
xfer f18 b18
xfer f17 b17
xfer f15 b15
xfer f14 b14
xfer f12 b12
xfer f11 b11
xfer f9 b9
xfer f8 b8
xfer f6 b6
xfer f5 b5
xfer f3 b3
xfer f2 b2
knit - f40 6
knit - b39 6
knit - b38 6
knit - f37 6
knit - b36 6
knit - b35 6
knit - f34 6
knit - b33 6
knit - b32 6
knit - f31 6
knit - b30 6
knit - b29 6
knit - f28 6
knit - b27 6
knit - b26 6
knit - f25 6
knit - b24 6
knit - b23 6
knit - f22 6
knit - b21 6
knit - b20 6
knit - f19 6
knit - b18 6
knit - b17 6
knit - f16 6
knit - b15 6
knit - b14 6
knit - f13 6
knit - b12 6
knit - b11 6
knit - f10 6
knit - b9 6
knit - b8 6
knit - f7 6
knit - b6 6
knit - b5 6
knit - f4 6
knit - b3 6
knit - b2 6
knit - f1 6
knit + f1 6
knit + b2 6
knit + b3 6
knit + f4 6
knit + b5 6
knit + b6 6
knit + f7 6
knit + b8 6
knit + b9 6
knit + f10 6
knit + b11 6
knit + b12 6
knit + f13 6
knit + b14 6
knit + b15 6
knit + f16 6
knit + b17 6
knit + b18 6
knit + f19 6
knit + b20 6
knit + b21 6
knit + f22 6
knit + b23 6
knit + b24 6
knit + f25 6
knit + b26 6
knit + b27 6
knit + f28 6
knit + b29 6
knit + b30 6
knit + f31 6
knit + b32 6
knit + b33 6
knit + f34 6
knit + b35 6
knit + b36 6
knit + f37 6
knit + b38 6
knit + b39 6
knit + f40 6
xfer b39 f39
xfer b38 f38
xfer b36 f36
xfer b35 f35
xfer b33 f33
xfer b32 f32
xfer b30 f30
xfer b29 f29
xfer b27 f27
xfer b26 f26
xfer b24 f24
xfer b23 f23
xfer b21 f21
xfer b20 f20
xfer b18 f18
xfer b17 f17
xfer b15 f15
xfer b14 f14
xfer b12 f12
xfer b11 f11
xfer b9 f9
xfer b8 f8
xfer b6 f6
xfer b5 f5
xfer b3 f3
xfer b2 f2
knit - f40 6
knit - f39 6
knit - f38 6
knit - f37 6
knit - f36 6
knit - f35 6
knit - f34 6
knit - f33 6
knit - f32 6
knit - f31 6
knit - f30 6
knit - f29 6
knit - f28 6
knit - f27 6
knit - f26 6
knit - f25 6
knit - f24 6
knit - f23 6
knit - f22 6
knit - f21 6
knit - f20 6
knit - f19 6
knit - f18 6
knit - f17 6
knit - f16 6
knit - f15 6
knit - f14 6
knit - f13 6
knit - f12 6
knit - f11 6
knit - f10 6
knit - f9 6
knit - f8 6
knit - f7 6
knit - f6 6
knit - f5 6
knit - f4 6
knit - f3 6
knit - f2 6
knit - f1 6
knit + f1 6
knit + f2 6
knit + f3 6
knit + f4 6
knit + f5 6
knit + f6 6
knit + f7 6
knit + f8 6
knit + f9 6
knit + f10 6
knit + f11 6
knit + f12 6
knit + f13 6
knit + f14 6
knit + f15 6
knit + f16 6
knit + f17 6
knit + f18 6
knit + f19 6
knit + f20 6
knit + f21 6
knit + f22 6
knit + f23 6
knit + f24 6
knit + f25 6
knit + f26 6
knit + f27 6
knit + f28 6
knit + f29 6
knit + f30 6
knit + f31 6
knit + f32 6
knit + f33 6
knit + f34 6
knit + f35 6
knit + f36 6
knit + f37 6
knit + f38 6
knit + f39 6
knit + f40 6
xfer f39 b39
xfer f38 b38
xfer f36 b36
xfer f35 b35
xfer f33 b33
xfer f32 b32
xfer f30 b30
xfer f29 b29
xfer f27 b27
xfer f26 b26
xfer f24 b24
xfer f23 b23
xfer f21 b21
xfer f20 b20
xfer f18 b18
xfer f17 b17
xfer f15 b15
xfer f14 b14
xfer f12 b12
xfer f11 b11
xfer f9 b9
xfer f8 b8
xfer f6 b6
xfer f5 b5
xfer f3 b3
xfer f2 b2
knit - f40 6
knit - b39 6
knit - b38 6
knit - f37 6
knit - b36 6
knit - b35 6
knit - f34 6
knit - b33 6
knit - b32 6
knit - f31 6
knit - b30 6
knit - b29 6
knit - f28 6
knit - b27 6
knit - b26 6
knit - f25 6
knit - b24 6
knit - b23 6
knit - f22 6
knit - b21 6
knit - b20 6
knit - f19 6
knit - b18 6
knit - b17 6
knit - f16 6
knit - b15 6
knit - b14 6
knit - f13 6
knit - b12 6
knit - b11 6
knit - f10 6
knit - b9 6
knit - b8 6
knit - f7 6
knit - b6 6
knit - b5 6
knit - f4 6
knit - b3 6
knit - b2 6
knit - f1 6
knit + f1 6
knit + b2 6
knit + b3 6
knit + f4 6
knit + b5 6
knit + b6 6
knit + f7 6
knit + b8 6
knit + b9 6
knit + f10 6
knit + b11 6
knit + b12 6
knit + f13 6
knit + b14 6
knit + b15 6
knit + f16 6
knit + b17 6
knit + b18 6
knit + f19 6
knit + b20 6
knit + b21 6
knit + f22 6
knit + b23 6
knit + b24 6
knit + f25 6
knit + b26 6
knit + b27 6
knit + f28 6
knit + b29 6
knit + b30 6
knit + f31 6
knit + b32 6
knit + b33 6
knit + f34 6
knit + b35 6
knit + b36 6
knit + f37 6
knit + b38 6
knit + b39 6
knit + f40 6
xfer b39 f39
xfer b38 f38
xfer b36 f36
xfer b35 f35
xfer b33 f33
xfer b32 f32
xfer b30 f30
xfer b29 f29
xfer b27 f27
xfer b26 f26
xfer b24 f24
xfer b23 f23
xfer b21 f21
xfer b20 f20
xfer b18 f18
xfer b17 f17
xfer b15 f15
xfer b14 f14
xfer b12 f12
xfer b11 f11
xfer b9 f9
xfer b8 f8
xfer b6 f6
xfer b5 f5
xfer b3 f3
xfer b2 f2
knit - f40 6
knit - f39 6
knit - f38 6
knit - f37 6
knit - f36 6
knit - f35 6
knit - f34 6
knit - f33 6
knit - f32 6
knit - f31 6
knit - f30 6
knit - f29 6
knit - f28 6
knit - f27 6
knit - f26 6
knit - f25 6
knit - f24 6
knit - f23 6
knit - f22 6
knit - f21 6
knit - f20 6
knit - f19 6
knit - f18 6
knit - f17 6
knit - f16 6
knit - f15 6
knit - f14 6
knit - f13 6
knit - f12 6
knit - f11 6
knit - f10 6
knit - f9 6
knit - f8 6
knit - f7 6
knit - f6 6
knit - f5 6
knit - f4 6
knit - f3 6
knit - f2 6
knit - f1 6
knit + f1 6
knit + f2 6
knit + f3 6
knit + f4 6
knit + f5 6
knit + f6 6
knit + f7 6
knit + f8 6
knit + f9 6
knit + f10 6
knit + f11 6
knit + f12 6
knit + f13 6
knit + f14 6
knit + f15 6
knit + f16 6
knit + f17 6
knit + f18 6
knit + f19 6
knit + f20 6
knit + f21 6
knit + f22 6
knit + f23 6
knit + f24 6
knit + f25 6
knit + f26 6
knit + f27 6
knit + f28 6
knit + f29 6
knit + f30 6
knit + f31 6
knit + f32 6
knit + f33 6
knit + f34 6
knit + f35 6
knit + f36 6
knit + f37 6
knit + f38 6
knit + f39 6
knit + f40 6
xfer f39 b39
xfer f38 b38
xfer f36 b36
xfer f35 b35
xfer f33 b33
xfer f32 b32
xfer f30 b30
xfer f29 b29
xfer f27 b27
xfer f26 b26
xfer f24 b24
xfer f23 b23
xfer f21 b21
xfer f20 b20
xfer f18 b18
xfer f17 b17
xfer f15 b15
xfer f14 b14
xfer f12 b12
xfer f11 b11
xfer f9 b9
xfer f8 b8
xfer f6 b6
xfer f5 b5
xfer f3 b3
xfer f2 b2
knit - f40 6
knit - b39 6
knit - b38 6
knit - f37 6
knit - b36 6
knit - b35 6
knit - f34 6
knit - b33 6
knit - b32 6
knit - f31 6
knit - b30 6
knit - b29 6
knit - f28 6
knit - b27 6
knit - b26 6
knit - f25 6
knit - b24 6
knit - b23 6
knit - f22 6
knit - b21 6
knit - b20 6
knit - f19 6
knit - b18 6
knit - b17 6
knit - f16 6
knit - b15 6
knit - b14 6
knit - f13 6
knit - b12 6
knit - b11 6
knit - f10 6
knit - b9 6
knit - b8 6
knit - f7 6
knit - b6 6
knit - b5 6
knit - f4 6
knit - b3 6
knit - b2 6
knit - f1 6
knit + f1 6
knit + b2 6
knit + b3 6
knit + f4 6
knit + b5 6
knit + b6 6
knit + f7 6
knit + b8 6
knit + b9 6
knit + f10 6
knit + b11 6
knit + b12 6
knit + f13 6
knit + b14 6
knit + b15 6
knit + f16 6
knit + b17 6
knit + b18 6
knit + f19 6
knit + b20 6
knit + b21 6
knit + f22 6
knit + b23 6
knit + b24 6
knit + f25 6
knit + b26 6
knit + b27 6
knit + f28 6
knit + b29 6
knit + b30 6
knit + f31 6
knit + b32 6
knit + b33 6
knit + f34 6
knit + b35 6
knit + b36 6
knit + f37 6
knit + b38 6
knit + b39 6
knit + f40 6
xfer b39 f39
xfer b38 f38
xfer b36 f36
xfer b35 f35
xfer b33 f33
xfer b32 f32
xfer b30 f30
xfer b29 f29
xfer b27 f27
xfer b26 f26
xfer b24 f24
xfer b23 f23
xfer b21 f21
xfer b20 f20
xfer b18 f18
xfer b17 f17
xfer b15 f15
xfer b14 f14
xfer b12 f12
xfer b11 f11
xfer b9 f9
xfer b8 f8
xfer b6 f6
xfer b5 f5
xfer b3 f3
xfer b2 f2
knit - f40 6
knit - f39 6
knit - f38 6
knit - f37 6
knit - f36 6
knit - f35 6
knit - f34 6
knit - f33 6
knit - f32 6
knit - f31 6
knit - f30 6
knit - f29 6
knit - f28 6
knit - f27 6
knit - f26 6
knit - f25 6
knit - f24 6
knit - f23 6
knit - f22 6
knit - f21 6
knit - f20 6
knit - f19 6
knit - f18 6
knit - f17 6
knit - f16 6
knit - f15 6
knit - f14 6
knit - f13 6
knit - f12 6
knit - f11 6
knit - f10 6
knit - f9 6
knit - f8 6
knit - f7 6
knit - f6 6
knit - f5 6
knit - f4 6
knit - f3 6
knit - f2 6
knit - f1 6
knit + f1 6
knit + f2 6
knit + f3 6
knit + f4 6
knit + f5 6
knit + f6 6
knit + f7 6
knit + f8 6
knit + f9 6
knit + f10 6
knit + f11 6
knit + f12 6
knit + f13 6
knit + f14 6
knit + f15 6
knit + f16 6
knit + f17 6
knit + f18 6
knit + f19 6
knit + f20 6
knit + f21 6
knit + f22 6
knit + f23 6
knit + f24 6
knit + f25 6
knit + f26 6
knit + f27 6
knit + f28 6
knit + f29 6
knit + f30 6
knit + f31 6
knit + f32 6
knit + f33 6
knit + f34 6
knit + f35 6
knit + f36 6
knit + f37 6
knit + f38 6
knit + f39 6
knit + f40 6
xfer f39 b39
xfer f38 b38
xfer f36 b36
xfer f35 b35
xfer f33 b33
xfer f32 b32
xfer f30 b30
xfer f29 b29
xfer f27 b27
xfer f26 b26
xfer f24 b24
xfer f23 b23
xfer f21 b21
xfer f20 b20
xfer f18 b18
xfer f17 b17
xfer f15 b15
xfer f14 b14
xfer f12 b12
xfer f11 b11
xfer f9 b9
xfer f8 b8
xfer f6 b6
xfer f5 b5
xfer f3 b3
xfer f2 b2
knit - f40 6
knit - b39 6
knit - b38 6
knit - f37 6
knit - b36 6
knit - b35 6
knit - f34 6
knit - b33 6
knit - b32 6
knit - f31 6
knit - b30 6
knit - b29 6
knit - f28 6
knit - b27 6
knit - b26 6
knit - f25 6
knit - b24 6
knit - b23 6
knit - f22 6
knit - b21 6
knit - b20 6
knit - f19 6
knit - b18 6
knit - b17 6
knit - f16 6
knit - b15 6
knit - b14 6
knit - f13 6
knit - b12 6
knit - b11 6
knit - f10 6
knit - b9 6
knit - b8 6
knit - f7 6
knit - b6 6
knit - b5 6
knit - f4 6
knit - b3 6
knit - b2 6
knit - f1 6
knit + f1 6
knit + b2 6
knit + b3 6
knit + f4 6
knit + b5 6
knit + b6 6
knit + f7 6
knit + b8 6
knit + b9 6
knit + f10 6
knit + b11 6
knit + b12 6
knit + f13 6
knit + b14 6
knit + b15 6
knit + f16 6
knit + b17 6
knit + b18 6
knit + f19 6
knit + b20 6
knit + b21 6
knit + f22 6
knit + b23 6
knit + b24 6
knit + f25 6
knit + b26 6
knit + b27 6
knit + f28 6
knit + b29 6
knit + b30 6
knit + f31 6
knit + b32 6
knit + b33 6
knit + f34 6
knit + b35 6
knit + b36 6
knit + f37 6
knit + b38 6
knit + b39 6
knit + f40 6
xfer b39 f39
xfer b38 f38
xfer b36 f36
xfer b35 f35
xfer b33 f33
xfer b32 f32
xfer b30 f30
xfer b29 f29
xfer b27 f27
xfer b26 f26
xfer b24 f24
xfer b23 f23
xfer b21 f21
xfer b20 f20
xfer b18 f18
xfer b17 f17
xfer b15 f15
xfer b14 f14
xfer b12 f12
xfer b11 f11
xfer b9 f9
xfer b8 f8
xfer b6 f6
xfer b5 f5
xfer b3 f3
xfer b2 f2
knit - f40 6
knit - f39 6
knit - f38 6
knit - f37 6
knit - f36 6
knit - f35 6
knit - f34 6
knit - f33 6
knit - f32 6
knit - f31 6
knit - f30 6
knit - f29 6
knit - f28 6
knit - f27 6
knit - f26 6
knit - f25 6
knit - f24 6
knit - f23 6
knit - f22 6
knit - f21 6
knit - f20 6
knit - f19 6
knit - f18 6
knit - f17 6
knit - f16 6
knit - f15 6
knit - f14 6
knit - f13 6
knit - f12 6
knit - f11 6
knit - f10 6
knit - f9 6
knit - f8 6
knit - f7 6
knit - f6 6
knit - f5 6
knit - f4 6
knit - f3 6
knit - f2 6
knit - f1 6
knit + f1 6
knit + f2 6
knit + f3 6
knit + f4 6
knit + f5 6
knit + f6 6
knit + f7 6
knit + f8 6
knit + f9 6
knit + f10 6
knit + f11 6
knit + f12 6
knit + f13 6
knit + f14 6
knit + f15 6
knit + f16 6
knit + f17 6
knit + f18 6
knit + f19 6
knit + f20 6
knit + f21 6
knit + f22 6
knit + f23 6
knit + f24 6
knit + f25 6
knit + f26 6
knit + f27 6
knit + f28 6
knit + f29 6
knit + f30 6
knit + f31 6
knit + f32 6
knit + f33 6
knit + f34 6
knit + f35 6
knit + f36 6
knit + f37 6
knit + f38 6
knit + f39 6
knit + f40 6
xfer f39 b39
xfer f38 b38
xfer f36 b36
xfer f35 b35
xfer f33 b33
xfer f32 b32
xfer f30 b30
xfer f29 b29
xfer f27 b27
xfer f26 b26
xfer f24 b24
xfer f23 b23
xfer f21 b21
xfer f20 b20
xfer f18 b18
xfer f17 b17
xfer f15 b15
xfer f14 b14
xfer f12 b12
xfer f11 b11
xfer f9 b9
xfer f8 b8
xfer f6 b6
xfer f5 b5
xfer f3 b3
xfer f2 b2
knit - f40 6
knit - b39 6
knit - b38 6
knit - f37 6
knit - b36 6
knit - b35 6
knit - f34 6
knit - b33 6
knit - b32 6
knit - f31 6
knit - b30 6
knit - b29 6
knit - f28 6
knit - b27 6
knit - b26 6
knit - f25 6
knit - b24 6
knit - b23 6
knit - f22 6
knit - b21 6
knit - b20 6
knit - f19 6
knit - b18 6
knit - b17 6
knit - f16 6
knit - b15 6
knit - b14 6
knit - f13 6
knit - b12 6
knit - b11 6
knit - f10 6
knit - b9 6
knit - b8 6
knit - f7 6
knit - b6 6
knit - b5 6
knit - f4 6
knit - b3 6
knit - b2 6
knit - f1 6
knit + f1 6
knit + b2 6
knit + b3 6
knit + f4 6
knit + b5 6
knit + b6 6
knit + f7 6
knit + b8 6
knit + b9 6
knit + f10 6
knit + b11 6
knit + b12 6
knit + f13 6
knit + b14 6
knit + b15 6
knit + f16 6
knit + b17 6
knit + b18 6
knit + f19 6
knit + b20 6
knit + b21 6
knit + f22 6
knit + b23 6
knit + b24 6
knit + f25 6
knit + b26 6
knit + b27 6
knit + f28 6
knit + b29 6
knit + b30 6
knit + f31 6
knit + b32 6
knit + b33 6
knit + f34 6
knit + b35 6
knit + b36 6
knit + f37 6
knit + b38 6
knit + b39 6
knit + f40 6
xfer b39 f39
xfer b38 f38
xfer b36 f36
xfer b35 f35
xfer b33 f33
xfer b32 f32
xfer b30 f30
xfer b29 f29
xfer b27 f27
xfer b26 f26
xfer b24 f24
xfer b23 f23
xfer b21 f21
xfer b20 f20
xfer b18 f18
xfer b17 f17
xfer b15 f15
xfer b14 f14
xfer b12 f12
xfer b11 f11
xfer b9 f9
xfer b8 f8
xfer b6 f6
xfer b5 f5
xfer b3 f3
xfer b2 f2
knit - f40 6
knit - f39 6
knit - f38 6
knit - f37 6
knit - f36 6
knit - f35 6
knit - f34 6
knit - f33 6
knit - f32 6
knit - f31 6
knit - f30 6
knit - f29 6
knit - f28 6
knit - f27 6
knit - f26 6
knit - f25 6
knit - f24 6
knit - f23 6
knit - f22 6
knit - f21 6
knit - f20 6
knit - f19 6
knit - f18 6
knit - f17 6
knit - f16 6
knit - f15 6
knit - f14 6
knit - f13 6
knit - f12 6
knit - f11 6
knit - f10 6
knit - f9 6
knit - f8 6
knit - f7 6
knit - f6 6
knit - f5 6
knit - f4 6
knit - f3 6
knit - f2 6
knit - f1 6
knit + f1 6
knit + f2 6
knit + f3 6
knit + f4 6
knit + f5 6
knit + f6 6
knit + f7 6
knit + f8 6
knit + f9 6
knit + f10 6
knit + f11 6
knit + f12 6
knit + f13 6
knit + f14 6
knit + f15 6
knit + f16 6
knit + f17 6
knit + f18 6
knit + f19 6
knit + f20 6
knit + f21 6
knit + f22 6
knit + f23 6
knit + f24 6
knit + f25 6
knit + f26 6
knit + f27 6
knit + f28 6
knit + f29 6
knit + f30 6
knit + f31 6
knit + f32 6
knit + f33 6
knit + f34 6
knit + f35 6
knit + f36 6
knit + f37 6
knit + f38 6
knit + f39 6
knit + f40 6
xfer f39 b39
xfer f38 b38
xfer f36 b36
xfer f35 b35
xfer f33 b33
xfer f32 b32
xfer f30 b30
xfer f29 b29
xfer f27 b27
xfer f26 b26
xfer f24 b24
xfer f23 b23
xfer f21 b21
xfer f20 b20
xfer f18 b18
xfer f17 b17
xfer f15 b15
xfer f14 b14
xfer f12 b12
xfer f11 b11
xfer f9 b9
xfer f8 b8
xfer f6 b6
xfer f5 b5
xfer f3 b3
xfer f2 b2
knit - f40 6
knit - b39 6
knit - b38 6
knit - f37 6
knit - b36 6
knit - b35 6
knit - f34 6
knit - b33 6
knit - b32 6
knit - f31 6
knit - b30 6
knit - b29 6
knit - f28 6
knit - b27 6
knit - b26 6
knit - f25 6
knit - b24 6
knit - b23 6
knit - f22 6
knit - b21 6
knit - b20 6
knit - f19 6
knit - b18 6
knit - b17 6
knit - f16 6
knit - b15 6
knit - b14 6
knit - f13 6
knit - b12 6
knit - b11 6
knit - f10 6
knit - b9 6
knit - b8 6
knit - f7 6
knit - b6 6
knit - b5 6
knit - f4 6
knit - b3 6
knit - b2 6
knit - f1 6
knit + f1 6
knit + b2 6
knit + b3 6
knit + f4 6
knit + b5 6
knit + b6 6
knit + f7 6
knit + b8 6
knit + b9 6
knit + f10 6
knit + b11 6
knit + b12 6
knit + f13 6
knit + b14 6
knit + b15 6
knit + f16 6
knit + b17 6
knit + b18 6
knit + f19 6
knit + b20 6
knit + b21 6
knit + f22 6
knit + b23 6
knit + b24 6
knit + f25 6
knit + b26 6
knit + b27 6
knit + f28 6
knit + b29 6
knit + b30 6
knit + f31 6
knit + b32 6
knit + b33 6
knit + f34 6
knit + b35 6
knit + b36 6
knit + f37 6
knit + b38 6
knit + b39 6
knit + f40 6
xfer b39 f39
xfer b38 f38
xfer b36 f36
xfer b35 f35
xfer b33 f33
xfer b32 f32
xfer b30 f30
xfer b29 f29
xfer b27 f27
xfer b26 f26
xfer b24 f24
xfer b23 f23
xfer b21 f21
xfer b20 f20
xfer b18 f18
xfer b17 f17
xfer b15 f15
xfer b14 f14
xfer b12 f12
xfer b11 f11
xfer b9 f9
xfer b8 f8
xfer b6 f6
xfer b5 f5
xfer b3 f3
xfer b2 f2
knit - f40 6
knit - f39 6
knit - f38 6
knit - f37 6
knit - f36 6
knit - f35 6
knit - f34 6
knit - f33 6
knit - f32 6
knit - f31 6
knit - f30 6
knit - f29 6
knit - f28 6
knit - f27 6
knit - f26 6
knit - f25 6
knit - f24 6
knit - f23 6
knit - f22 6
knit - f21 6
knit - f20 6
knit - f19 6
knit - f18 6
knit - f17 6
knit - f16 6
knit - f15 6
knit - f14 6
knit - f13 6
knit - f12 6
knit - f11 6
knit - f10 6
knit - f9 6
knit - f8 6
knit - f7 6
knit - f6 6
knit - f5 6
knit - f4 6
knit - f3 6
knit - f2 6
knit - f1 6
knit + f1 6
knit + f2 6
knit + f3 6
knit + f4 6
knit + f5 6
knit + f6 6
knit + f7 6
knit + f8 6
knit + f9 6
knit + f10 6
knit + f11 6
knit + f12 6
knit + f13 6
knit + f14 6
knit + f15 6
knit + f16 6
knit + f17 6
knit + f18 6
knit + f19 6
knit + f20 6
knit + f21 6
knit + f22 6
knit + f23 6
knit + f24 6
knit + f25 6
knit + f26 6
knit + f27 6
knit + f28 6
knit + f29 6
knit + f30 6
knit + f31 6
knit + f32 6
knit + f33 6
knit + f34 6
knit + f35 6
knit + f36 6
knit + f37 6
knit + f38 6
knit + f39 6
knit + f40 6
xfer f39 b39
xfer f38 b38
xfer f36 b36
xfer f35 b35
xfer f33 b33
xfer f32 b32
xfer f30 b30
xfer f29 b29
xfer f27 b27
xfer f26 b26
xfer f24 b24
xfer f23 b23
xfer f21 b21
xfer f20 b20
xfer f18 b18
xfer f17 b17
xfer f15 b15
xfer f14 b14
xfer f12 b12
xfer f11 b11
xfer f9 b9
xfer f8 b8
xfer f6 b6
xfer f5 b5
xfer f3 b3
xfer f2 b2
outhook 6
