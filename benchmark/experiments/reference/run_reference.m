% Runs the reference MATLAB code of MCOA or COA (GitHub coedv-hub/MCOA, folder
% "Exp1_UAV path planning", NOT part of this repository: fetch it yourself) under GNU Octave,
% on the paper's 5-UAV cost or on Schwefel 2.26, one CSV row per seed. This file is ours; it
% only calls the reference's own functions (CreateModel, fun_info, MCOA/COA, MyCost).
%
%   cd /tmp/somewhere && octave-cli --no-gui --eval \
%     "addpath('REPO/benchmark/reference'); run_reference('REF/Exp1_UAV path planning', \
%      'MCOA', 'uav', 50, 100, 1:20, 'ref-uav.csv')"
%
% problem: 'uav' (fun_info('F1'), the paper's experiment with the reference's own Cost.m),
% 'uav-port' (the same bounds, the port's cost through paper_cost_oct.oct, which must be on the
% path: build-octave-cost.sh; about 500 times faster, the same values) or 'schwefel30'
% (Schwefel 2.26, -sum x sin(sqrt|x|) on [-500, 500]^30). Seeds: rand('twister', s) and randn('state', s) before
% each run. Columns: algorithm, problem, seed, N, T, best (what the reference returns: its XG,
% which opposition improvements never reach), J1..J4 of that point (sum over UAVs; NaN for
% Schwefel), evaluations, seconds, best_evaluated (the smallest value of any point it evaluated,
% what the port's optimizers return).
function run_reference(refdir, algorithm, problem, N, T, seeds, out)
  addpath(refdir);
  global model
  global mcoa_ref_evals
  global mcoa_ref_min
  model = CreateModel();
  if strcmp(problem, 'uav')
    [lb, ub, dim, f] = fun_info('F1');
  elseif strcmp(problem, 'uav-port')
    [lb, ub, dim] = fun_info('F1');
    f = @paper_cost_oct;
  elseif strcmp(problem, 'schwefel30')
    dim = 30; lb = -500 * ones(1, dim); ub = 500 * ones(1, dim);
    f = @(x) -sum(x .* sin(sqrt(abs(x))));
  else
    error('run_reference: unknown problem %s (uav, uav-port, schwefel30)', problem);
  end
  counted = @(x) count_and_call(f, x);
  algo = str2func(algorithm);
  fid = fopen(out, 'a');
  if ftell(fid) == 0
    fprintf(fid, 'algorithm,problem,seed,N,T,best,J1,J2,J3,J4,evaluations,seconds,best_evaluated\n');
  end
  for s = seeds
    rand('twister', s); randn('state', s);
    mcoa_ref_evals = 0;
    mcoa_ref_min = inf;
    tic;
    [best, x] = algo(N, T, lb, ub, dim, counted);
    secs = toc;
    J = nan(1, 4);
    if strcmp(problem, 'uav-port')
      [~, J] = paper_cost_oct(x);
    elseif strcmp(problem, 'uav')
      J = zeros(1, 4);
      nu = length(x) / (3 * model.n);
      for u = 1:nu
        J = J + MyCost(x((u - 1) * 3 * model.n + 1:u * 3 * model.n), 2);
      end
    end
    fprintf(fid, '%s,%s,%d,%d,%d,%.10g,%.10g,%.10g,%.10g,%.10g,%d,%.2f,%.10g\n', algorithm, problem, s, N, T, best, J, ...
            mcoa_ref_evals, secs, mcoa_ref_min);
    fflush(fid);
  end
  fclose(fid);
end

function y = count_and_call(f, x)
  global mcoa_ref_evals
  global mcoa_ref_min
  mcoa_ref_evals = mcoa_ref_evals + 1;
  y = f(x);
  mcoa_ref_min = min(mcoa_ref_min, y);
end
