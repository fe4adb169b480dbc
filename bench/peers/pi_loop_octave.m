% Peer benchmark (issue 6): the PI loop of pi_loop.json in Octave with octave-control.
% The Mach 0.9 plant (Table A-2, data/afti_f16.json) discretised exactly (c2d, zoh) at T, Porter's
% PI law u = K1 e + K2 Z, Z(k+1) = Z(k) + T e(k), K1 = H^-1 Sigma, K2 = rho K1, H = C Psi, closed
% with feedback() and simulated with lsim for t_final seconds, logging y every tick.
% usage: octave-cli pi_loop_octave.m <afti_f16.json> <t_final> <out.csv>
args = argv();
data_file = args{1}; t_final = str2double(args{2}); out_file = args{3};
pkg load control
tic0 = tic;
d = jsondecode(fileread(data_file)).conditions(1).derivatives;
A = [0 0 0 1;
     d.X_theta d.X_u d.X_alpha d.X_q;
     d.Z_theta d.Z_u d.Z_alpha d.Z_q;
     d.M_theta d.M_u d.M_alpha d.M_q];
B = [0 0; d.X_de d.X_df; d.Z_de d.Z_df; d.M_de d.M_df];
C = [1 0 -1 0; 0 0 0 1];
T = 0.01; Sigma = diag([0.3 0.7]); rho = 0.8;
plant = c2d(ss(A, B, C, zeros(2)), T, 'zoh');
H = C * plant.b;
K1 = H \ Sigma; K2 = rho * K1;
pi_law = ss(eye(2), T * eye(2), K2, K1, T);      % e -> u
loop = feedback(plant * pi_law, eye(2));          % r -> y
t = (0:round(t_final / T))' * T;
r = repmat([1 0], numel(t), 1);
y = lsim(loop, r, t);
elapsed = toc(tic0);
f = fopen(out_file, 'w');
fprintf(f, 'time,y1,y2\n');
fprintf(f, '%.17g,%.17g,%.17g\n', [t y]');
fclose(f);
printf('octave: %d ticks in %.3f s (load, discretise, simulate)\n', numel(t) - 1, elapsed);
