import numpy as np, sys
def load(path):
    with open(path) as f: hdr=f.readline().strip().split(',')
    a=np.loadtxt(path,delimiter=',',skiprows=1)
    return {h:a[:,i] for i,h in enumerate(hdr)}
def show(d,t0,t1,cols,fmt='%8.3f'):
    m=(d['t']>=t0-1e-9)&(d['t']<=t1+1e-9)
    print(' '.join('%8s'%c[-8:] for c in cols))
    for i in np.nonzero(m)[0]:
        print(' '.join(fmt%d[c][i] for c in cols))
