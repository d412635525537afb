% Times the five handout cases under Octave's ode45 (MATLAB's defaults:
% RelTol 1e-3, AbsTol 1e-6, Refine 4). Prints one line per case:
%   name median_ms min_ms points
% Times are CPU seconds (cputime). Called by benchmarks/solve.py with `repeat` set.
if ~exist('repeat', 'var'), repeat = 11; end
V0 = 100/3.6;
cases = {
  'pendulum',   @() ode45(@(t,z) pendulum_eom(t,z,9.81,3,1,1), [0 10], [30*pi/180; 0]);
  'one_mass',   @() ode45(@(t,z) quarter_1mass_eom(t,z,9.8,440,22000,2800), [0 10], [0; 0]);
  'two_masses', @() ode45(@(t,z) quarter_2mass_eom(t,z,9.81,40,400,22000,190000,2800), [0 10], [0; 0; 0; 0]);
  'accelerate', @() ode45(@(t,z) tyre_forces_eom(t,z,300,1,0.3,0.18,1.5,3000,500), [0 10], [0; 0; 0]);
  'brake',      @() ode45(@(t,z) tyre_forces_eom(t,z,300,1,0.3,0.18,1.5,3000,-300), [0 10], [0; V0; V0/0.3]);
};
for k = 1:rows(cases)
  solve = cases{k, 2};
  [t, Z] = solve();  % warm-up
  times = zeros(1, repeat);
  for r = 1:repeat
    start = cputime; [t, Z] = solve(); times(r) = cputime - start;
  end
  printf('%s %.3f %.3f %d\n', cases{k, 1}, 1e3*median(times), 1e3*min(times), numel(t));
end
