// Peer benchmark (issue 6): the PI loop of pi_loop.json as a Scilab Xcos diagram, built here as
// scs_m and run with xcos_simulate(scs_m, 4) (no display). CLSS: the Mach 0.9 plant of Table A-2
// (data/afti_f16.json) as a continuous state-space block; DLSS: Porter's PI law u = K1 e + K2 Z,
// Z(k+1) = Z(k) + T e(k), K1 = H^-1 Sigma, K2 = rho K1, H = C Psi, clocked at T by SampleCLK;
// TOWS_c logs y every tick. Solver LSodar with atol = rtol = 1e-10 (matched accuracy: the output
// within 1e-8 of the exact ZOH solution).
// usage: scilab-cli -nwni -quit -f pi_loop_xcos.sce -args <afti_f16.json> <t_final> <out.csv>
args = sciargs();
n = size(args, "*");
data_file = args(n - 2); t_final = evstr(args(n - 1)); out_file = args(n);
tic();
loadXcosLibs(); loadScicos();

d = fromJSON(data_file, "file");
dv = d.conditions(1).derivatives;
function v = deriv(name)
  v = dv(name);
endfunction
A = [0 0 0 1;
     deriv("X''theta") deriv("X''u") deriv("X''alpha") deriv("X''q");
     deriv("Z''theta") deriv("Z''u") deriv("Z''alpha") deriv("Z''q");
     deriv("M''theta") deriv("M''u") deriv("M''alpha") deriv("M''q")];
B = [0 0; deriv("X''de") deriv("X''df"); deriv("Z''de") deriv("Z''df"); deriv("M''de") deriv("M''df")];
C = [1 0 -1 0; 0 0 0 1];
T = 0.01; Sigma = diag([0.3 0.7]); rho = 0.8;
E = expm([A B; zeros(2, 6)] * T);
Psi = E(1:4, 5:6);
H = C * Psi;
K1 = H \ Sigma; K2 = rho * K1;
N = round(t_final / T);

format("v", 25);  // sci2exp below: full double precision in the context
scs_m = scicos_diagram();
scs_m.props.tf = t_final + T / 2;  // the last tick at t_final is logged
scs_m.props.tol = [1e-10; 1e-10; 1e-10; t_final + 1; 0; 0; 0];  // atol rtol ttol deltat scale solver(LSodar) hmax
// Block parameters are expressions evaluated in the diagram context, as in the editor.
scs_m.props.context = ["Ap = " + sci2exp(A, 0); "Bp = " + sci2exp(B, 0); "Cp = " + sci2exp(C, 0);
                       "K1 = " + sci2exp(K1, 0); "K2 = " + sci2exp(K2, 0); "T = " + sci2exp(T, 0)];

r = CONST_m("define"); r.graphics.exprs = "[1;0]";
err = SUMMATION("define"); err.graphics.exprs = ["1"; "[1;-1]"; "0"];
law = DLSS("define"); law.graphics.exprs = ["eye(2,2)"; "T*eye(2,2)"; "K2"; "K1"; "[0;0]"];
plant = CLSS("define"); plant.graphics.exprs = ["Ap"; "Bp"; "Cp"; "zeros(2,2)"; "zeros(4,1)"];
clk = SampleCLK("define"); clk.graphics.exprs = ["T"; "0"];
logy = TOWS_c("define"); logy.graphics.exprs = [string(N + 1); "ylog"; "0"];
split = SPLIT_f("define"); split.model.in = 2; split.model.out = [2; 2];
csplit = CLKSPLIT_f("define");

scs_m.objs(1) = r; scs_m.objs(2) = err; scs_m.objs(3) = law; scs_m.objs(4) = plant;
scs_m.objs(5) = clk; scs_m.objs(6) = logy; scs_m.objs(7) = split; scs_m.objs(8) = csplit;
function l = wire(a, pa, b, pb)
  l = scicos_link(xx = [0; 0], yy = [0; 0], ct = [1, 1], from = [a, pa, 0], to = [b, pb, 1]);
endfunction
function l = event(a, pa, b, pb)
  l = scicos_link(xx = [0; 0], yy = [0; 0], ct = [5, -1], from = [a, pa, 0], to = [b, pb, 1]);
endfunction
scs_m.objs(9) = wire(1, 1, 2, 1);   // r -> error.u1
scs_m.objs(10) = wire(2, 1, 3, 1);  // e -> law
scs_m.objs(11) = wire(3, 1, 4, 1);  // u -> plant
scs_m.objs(12) = wire(4, 1, 7, 1);  // y -> split
scs_m.objs(13) = wire(7, 1, 2, 2);  // y -> error.u2
scs_m.objs(14) = wire(7, 2, 6, 1);  // y -> log
scs_m.objs(15) = event(5, 1, 8, 1); // clock -> clock split
scs_m.objs(16) = event(8, 1, 3, 1); // -> law
scs_m.objs(17) = event(8, 2, 6, 1); // -> log
t_build = toc();

tic();
xcos_simulate(scs_m, 4);
t_sim = toc();

fd = mopen(out_file, "w");
mfprintf(fd, "time,y1,y2\n");
mfprintf(fd, "%.17g,%.17g,%.17g\n", [ylog.time, ylog.values]);
mclose(fd);
mprintf("xcos: %d ticks, build %.3f s, simulate %.3f s\n", N, t_build, t_sim);
