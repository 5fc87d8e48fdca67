import sys, numpy as np
for r in sys.argv[1:]:
  q=np.genfromtxt('runs/%s/discharge.csv'%r,delimiter=',',names=True)
  g=np.genfromtxt('runs/%s/gauges.csv'%r,delimiter=',',names=True)
  out=[]
  for n in ['G10','G20','G30','G40']:
    m=q['t']>=2.3
    out.append('%s q %.4f ubar %.3f'%(n,q[n][m].mean(),(q[n][m]/g[n][m]).mean()))
  print('%-18s'%r,' | '.join(out))
print('Stoker q2 %.4f u2 %.3f' % (0.1715*1.3676, 1.3676))
