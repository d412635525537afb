function zdot = quarter_2mass_eom(t, z, g, mu, ms, K, kt, c)
  % Session 2, Task 2.2: two masses on a 0.15 m step at t = 2 s (the handout's k is K).
  if t <= 2
    y = 0;
  else
    y = 0.15;
  end
  zdot = [z(2);
          -g - (K/ms)*(z(1) - z(3)) - (c/ms)*(z(2) - z(4));
          z(4);
          -g - (kt/mu)*(z(3) - y) + (K/mu)*(z(1) - z(3)) + (c/mu)*(z(2) - z(4))];
end
