import sys, pickle, numpy as np
import os; sys.path.insert(0,os.path.dirname(os.path.abspath(__file__))); from ts import load
def get(path):
    import os
    pk=path+'.pkl'
    if os.path.exists(pk) and os.path.getmtime(pk)>os.path.getmtime(path): return pickle.load(open(pk,'rb'))
    d=load(path); pickle.dump(d,open(pk,'wb')); return d
legs=['LF','RF','LH','RH']
contra={'LF':'RF','RF':'LF','LH':'RH','RH':'LH'}
ipsi={'LF':'LH','RF':'RH','LH':'LF','RH':'RF'}
def liftoffs(d,leg,t0=2.0,minsw=0.06):
    st=d[leg+'_stance']; t=d['t']; out=[]
    i=1; n=len(t)
    while i<n:
        if st[i-1]>=0.5 and st[i]<0.5 and t[i]>=t0:
            j=i
            while j<n and st[j]<0.5: j+=1
            if j>=n: break
            out.append((i,j,t[j]-t[i]<minsw-1e-9)); i=j
        else: i+=1
    return out
def rg_phase(d,leg,i):
    # phase since last downward zero crossing of rg (start of extensor phase), in cycles
    rg=d[leg+'_rg']; t=d['t']
    k=i
    while k>0 and not (rg[k-1]>=0 and rg[k]<0): k-=1
    k2=k-1
    while k2>0 and not (rg[k2-1]>=0 and rg[k2]<0): k2-=1
    per=t[k]-t[k2] if k2>0 else 1.0
    return (t[i]-t[k])/per, t[i]-t[k]
