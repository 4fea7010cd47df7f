% The benchmark's Octave peer: the control package's freqresp on the limb model's state space.
%
% Usage: octave-cli --no-gui --norc --quiet octave_response.m MODEL.json EXPORT_DIR REPETITIONS [OUT.json]
%
% Reads the same model file as the C++ benchmark (jsondecode, Octave >= 7) and the grid it
% exported, builds the equivalent state-space model (as tremor's state_space(): x = [f; f'; q; q'],
% 2 states per muscle and per DOF, output q), times freqresp over the whole grid, and checks the
% result against the C++ one. Only freqresp is timed: building the model is done once, as the C++
% side builds its workspace once.
1;  % a script file, not a function file

function muscles = as_cell(muscles)
  % jsondecode gives a struct array when every muscle has the same fields, a cell array otherwise.
  if (! iscell (muscles))
    muscles = num2cell (muscles);
  endif
endfunction

function [a, b, c] = limb_state_space (doc)
  t1_default = 0.030;
  t2_default = 0.040;
  if (isfield (doc, "t1_s")) t1_default = doc.t1_s; endif
  if (isfield (doc, "t2_s")) t2_default = doc.t2_s; endif
  muscles = as_cell (doc.muscles);
  m = numel (muscles);
  n = numel (doc.dofs);
  inertia = doc.inertia_kg_m2;
  damping = doc.damping_N_m_s_per_rad;
  stiffness = doc.stiffness_N_m_per_rad;
  moment_arm = doc.moment_arm_m;
  states = 2 * m + 2 * n;
  a = zeros (states, states);
  b = zeros (states, m);
  for k = 1:m
    mu = muscles{k};
    t1 = t1_default; t2 = t2_default;
    if (isfield (mu, "t1_s")) t1 = mu.t1_s; endif
    if (isfield (mu, "t2_s")) t2 = mu.t2_s; endif
    tt = t1 * t2;
    a(k, m + k) = 1;
    a(m + k, k) = -1 / tt;
    a(m + k, m + k) = -(t1 + t2) / tt;
    b(m + k, k) = mu.peak_force_N / tt;
  endfor
  q = 2 * m + (1:n);
  v = 2 * m + n + (1:n);
  a(q, v) = eye (n);
  a(v, 1:m) = inertia \ moment_arm;
  a(v, q) = -(inertia \ stiffness);
  a(v, v) = -(inertia \ damping);
  c = zeros (n, states);
  c(:, q) = eye (n);
endfunction

function values = read_doubles (path)
  fid = fopen (path, "r");
  if (fid < 0) error ("cannot read %s", path); endif
  values = fread (fid, Inf, "double", 0, "ieee-le");
  fclose (fid);
endfunction

args = argv ();
if (numel (args) < 3)
  error ("usage: octave_response.m MODEL.json EXPORT_DIR REPETITIONS [OUT.json]");
endif
model_path = args{1};
export_dir = args{2};
repetitions = str2double (args{3});

pkg load control
doc = jsondecode (fileread (model_path));
[a, b, c] = limb_state_space (doc);
n = rows (c);
m = columns (b);
sys = ss (a, b, c, zeros (n, m));

frequencies_hz = read_doubles (fullfile (export_dir, "frequencies_hz.f64"));
points = numel (frequencies_hz);
w = 2 * pi * frequencies_hz;
raw = read_doubles (fullfile (export_dir, "response_full.f64"));
parts = reshape (raw, 2, m, n, points);            % [re/im, muscle, DOF, frequency]
reference = permute (reshape (parts(1, :, :, :) + 1i * parts(2, :, :, :), m, n, points), [2 1 3]);

h = freqresp (sys, w);                             % n x m x points; also warms up
magnitude = abs (reference);
floor_f = 1e-12 * max (reshape (magnitude, n * m, points), [], 1);
difference = max (reshape (abs (h - reference) ./ max (magnitude, reshape (floor_f, 1, 1, points)), [], 1));

per_point = zeros (repetitions, 1);
for r = 1:repetitions
  start = tic ();
  h = freqresp (sys, w);
  per_point(r) = toc (start) / points;
endfor

result = struct ("peer", "octave-control",
                 "octave_version", version (),
                 "control_version", pkg ("describe", "control"){1}.version,
                 "blas", version ("-blas"),
                 "lapack", version ("-lapack"),
                 "states", rows (a),
                 "frequency_points", points,
                 "repetitions", repetitions,
                 "seconds_per_point_min", min (per_point),
                 "seconds_per_point_median", median (per_point),
                 "max_relative_difference_vs_cpp", difference);
text = jsonencode (result);
if (numel (args) >= 4)
  fid = fopen (args{4}, "w");
  fputs (fid, text);
  fputs (fid, "\n");
  fclose (fid);
endif
disp (text);
if (! (difference < 1e-9))
  exit (1);
endif
