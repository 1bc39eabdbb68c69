import sys; import os; sys.path.insert(0,os.path.dirname(os.path.abspath(__file__))); from events import *
from scipy import signal
d=get(sys.argv[1]); t=d['t']; dt=t[1]-t[0]; fs=1/dt
m=(t>=2.0)
for leg in sys.argv[2].split(','):
  st=(d[leg+'_swing_law']<0.5)
  for c in [leg+'_grf',leg+'_elbow_velocity',leg+'_wrist_velocity',leg+'_shoulder_velocity']:
    x=d[c][m]
    f,P=signal.welch(x,fs=fs,nperseg=256)
    tot=P.sum(); 
    bands=[(0,10),(10,40),(40,80),(80,150),(150,300),(300,501)]
    fr=[P[(f>=a)&(f<b)].sum()/tot for a,b in bands]
    hp=signal.filtfilt(*signal.butter(3,40/(fs/2),'high'),x)
    print('%-20s rms=%.2f hp40rms=%.2f peak=%.0fHz bands %s'%(c,np.sqrt(np.mean(x**2)),np.sqrt(np.mean(hp**2)),f[np.argmax(P*(f>20))],' '.join('%.2f'%v for v in fr)))
